# The pipeline, lowest stage first (docs/architecture.md). A stage's library
# links only the stages below it.
set(BRISTLEBOT_SRC ${CMAKE_CURRENT_SOURCE_DIR})

# bristlebot_stage(NAME SOURCES... [DEPENDS stages...] [LINK external...])
function(bristlebot_stage name)
  cmake_parse_arguments(S "" "" "SOURCES;DEPENDS;LINK" ${ARGN})
  add_library(bristlebot_${name} STATIC ${S_SOURCES})
  add_library(bristlebot::${name} ALIAS bristlebot_${name})
  target_include_directories(bristlebot_${name} PUBLIC $<BUILD_INTERFACE:${BRISTLEBOT_SRC}>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bristlebot> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(deps)
  foreach(d IN LISTS S_DEPENDS)
    list(APPEND deps bristlebot_${d})
  endforeach()
  target_link_libraries(bristlebot_${name} PUBLIC ${deps} ${S_LINK} PRIVATE $<BUILD_INTERFACE:bristlebot_warnings>)
  set_target_properties(bristlebot_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME bristlebot_${name})
endfunction()

# base: the error hierarchy (header only).
add_library(bristlebot_base INTERFACE)
add_library(bristlebot::base ALIAS bristlebot_base)
target_include_directories(bristlebot_base INTERFACE $<BUILD_INTERFACE:${BRISTLEBOT_SRC}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bristlebot> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(bristlebot_base PROPERTIES EXPORT_NAME base)

add_subdirectory(model)
add_subdirectory(series)
add_subdirectory(solve)
add_subdirectory(engine)
add_subdirectory(check)
add_subdirectory(emit)
add_subdirectory(numerics)
add_subdirectory(verify)
add_subdirectory(physical)
add_subdirectory(resum)
add_subdirectory(app)
add_subdirectory(cli)

# --- installation: libraries, public headers, CMake package, pkg-config ------
# find_package(bristlebot CONFIG REQUIRED) gives bristlebot::<stage> for every
# stage; the package finds GiNaC/CLN (pkg-config), Eigen, Boost and
# nlohmann_json for the consumer (cmake/bristlebotConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(BRISTLEBOT_STAGES model series solve engine check emit numerics verify physical resum app)
set(stage_targets bristlebot_base bristlebot_flint)
foreach(s IN LISTS BRISTLEBOT_STAGES)
  list(APPEND stage_targets bristlebot_${s})
endforeach()
install(TARGETS ${stage_targets} EXPORT bristlebotTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bristlebot)
install(DIRECTORY ${BRISTLEBOT_SRC}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bristlebot
        FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bristlebot)
install(EXPORT bristlebotTargets NAMESPACE bristlebot:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bristlebotConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bristlebotConfig.cmake INSTALL_DESTINATION ${config_dir} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bristlebotConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bristlebotConfig.cmake ${PROJECT_BINARY_DIR}/bristlebotConfigVersion.cmake
        DESTINATION ${config_dir})
# pkg-config: one package, every stage library in link order (highest first).
set(pc_libs "")
foreach(s app physical resum verify numerics emit check engine solve series model)
  string(APPEND pc_libs " -lbristlebot_${s}")
endforeach()
file(RELATIVE_PATH pc_prefix_from_pcfiledir /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/bristlebot.pc.in ${PROJECT_BINARY_DIR}/bristlebot.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/bristlebot.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
