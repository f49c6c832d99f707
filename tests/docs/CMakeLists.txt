# The documents' commands (tests/docs/doc_blocks.py): every fenced block of
# README.md and docs/*.md is either run and compared with what it shows or
# marked `<!-- not tested: why -->`; one ctest case per document, label `docs`.
# They need the Python module (the documents' Python blocks) and run the
# Release build only: the sanitizer job builds no module.
if(NOT TARGET bristlebot_python)
  return()
endif()
file(GLOB doc_pages RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(page IN LISTS doc_pages)
  get_filename_component(stem ${page} NAME_WE)
  add_test(NAME docs.${stem}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_blocks.py ${PROJECT_SOURCE_DIR}/${page}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.${stem} PROPERTIES LABELS docs)
  bristlebot_timeout(300 docs.${stem})
endforeach()
# The extractor itself: a document whose shown output is wrong, an unmarked
# block and a wrong exit status must each fail it.
add_test(NAME docs.extractor_fails_on_wrong_docs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_blocks.py ${CMAKE_CURRENT_SOURCE_DIR}/doc_blocks.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(docs.extractor_fails_on_wrong_docs PROPERTIES LABELS docs)
# docs/figures reproduced byte for byte (the PNGs where the rendering packages
# are those of docs/figures/png-environment.txt), ~10 s.
add_test(NAME docs.figures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:bristlebot>)
set_tests_properties(docs.figures PROPERTIES LABELS docs)
bristlebot_timeout(300 docs.figures)
