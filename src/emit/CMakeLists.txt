# Emitters: JSON, LaTeX, C++.
bristlebot_stage(emit
  SOURCES json_writer.cpp output_file.cpp latex_document.cpp cpp_code.cpp formula_export.cpp sympy_export.cpp
    mathematica_export.cpp matlab_export.cpp
  DEPENDS engine
  LINK nlohmann_json::nlohmann_json)
