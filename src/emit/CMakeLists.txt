# Emitters: JSON, LaTeX, C++.
bristlebot_stage(emit
  SOURCES json_writer.cpp output_file.cpp paper_errata.cpp latex_document.cpp cpp_code.cpp
  DEPENDS engine
  LINK nlohmann_json::nlohmann_json)
