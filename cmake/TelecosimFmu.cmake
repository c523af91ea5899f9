# Packaging of FMI 2.0 Co-Simulation FMUs.
#
# telecosim_add_fmu(NAME <modelIdentifier> SOURCES <src>... [LINK_LIBRARIES <lib>...]
#                   [RESOURCES <file-or-dir>...])
#   Builds a component written with the fmu_api framework: its sources define
#   telecosim::fmu::model_info() and create_slave(). Produces
#     <NAME>            the shared library (only fmi2* symbols exported),
#     <NAME>_describe   the build-time generator of modelDescription.xml,
#     <NAME>_fmu        the target that zips ${TELECOSIM_FMU_DIR}/<NAME>.fmu.
#
# telecosim_package_fmu(NAME <modelIdentifier> LIBRARY <target> MODEL_DESCRIPTION <xml>
#                       [RESOURCES <file-or-dir>...])
#   Zips any FMU binary with its modelDescription.xml (used directly for FMUs
#   not written with the framework).
#
# The FMU is also left unpacked in <build>/<dir>/<NAME>.fmu.d for inspection.

set(TELECOSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus CACHE INTERNAL "Where .fmu files are written")
set(TELECOSIM_FMI2_EXPORTS_MAP ${CMAKE_CURRENT_LIST_DIR}/fmi2_exports.map)

function(telecosim_package_fmu)
  cmake_parse_arguments(ARG "" "NAME;LIBRARY;MODEL_DESCRIPTION" "RESOURCES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_LIBRARY OR NOT ARG_MODEL_DESCRIPTION)
    message(FATAL_ERROR "telecosim_package_fmu: NAME, LIBRARY and MODEL_DESCRIPTION are required")
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.fmu.d)
  set(fmu ${TELECOSIM_FMU_DIR}/${ARG_NAME}.fmu)
  set(copy_resources "")
  set(resource_files "")
  foreach(resource IN LISTS ARG_RESOURCES)
    get_filename_component(abs ${resource} ABSOLUTE)
    if(IS_DIRECTORY ${abs})
      list(APPEND copy_resources COMMAND ${CMAKE_COMMAND} -E copy_directory ${abs} ${stage}/resources)
      file(GLOB_RECURSE files CONFIGURE_DEPENDS ${abs}/*)
      list(APPEND resource_files ${files})
    else()
      list(APPEND copy_resources COMMAND ${CMAKE_COMMAND} -E copy ${abs} ${stage}/resources/)
      list(APPEND resource_files ${abs})
    endif()
  endforeach()
  add_custom_command(
    OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${stage}/resources
            ${TELECOSIM_FMU_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${ARG_LIBRARY}>
            ${stage}/binaries/linux64/${ARG_NAME}.so
    COMMAND ${CMAKE_COMMAND} -E copy ${ARG_MODEL_DESCRIPTION} ${stage}/modelDescription.xml
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip
            modelDescription.xml binaries resources
    DEPENDS ${ARG_LIBRARY} ${ARG_MODEL_DESCRIPTION} ${resource_files}
    COMMENT "Packaging ${ARG_NAME}.fmu"
    VERBATIM)
  add_custom_target(${ARG_NAME}_fmu ALL DEPENDS ${fmu})
  set_target_properties(${ARG_NAME}_fmu PROPERTIES FMU_FILE ${fmu} FMU_DIRECTORY ${stage})
endfunction()

function(telecosim_add_fmu)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LINK_LIBRARIES;RESOURCES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "telecosim_add_fmu: NAME and SOURCES are required")
  endif()
  # The component is compiled once and linked into both the FMU binary and
  # the description generator, so the XML always matches the binary.
  add_library(${ARG_NAME}_model OBJECT ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME}_model PUBLIC telecosim::fmu_framework ${ARG_LINK_LIBRARIES})
  telecosim_warnings(${ARG_NAME}_model)

  add_library(${ARG_NAME} MODULE)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_NAME}_model telecosim_fmi2_abi)
  target_link_options(${ARG_NAME} PRIVATE -Wl,--exclude-libs,ALL
                      -Wl,--version-script=${TELECOSIM_FMI2_EXPORTS_MAP})
  set_target_properties(${ARG_NAME} PROPERTIES LINK_DEPENDS ${TELECOSIM_FMI2_EXPORTS_MAP})
  set_target_properties(${ARG_NAME} PROPERTIES PREFIX "" OUTPUT_NAME ${ARG_NAME})

  add_executable(${ARG_NAME}_describe)
  target_link_libraries(${ARG_NAME}_describe PRIVATE ${ARG_NAME}_model telecosim_describe_main)

  set(xml ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_modelDescription.xml)
  add_custom_command(
    OUTPUT ${xml}
    COMMAND ${ARG_NAME}_describe ${xml}
    DEPENDS ${ARG_NAME}_describe
    COMMENT "Generating modelDescription.xml of ${ARG_NAME}"
    VERBATIM)
  telecosim_package_fmu(NAME ${ARG_NAME} LIBRARY ${ARG_NAME} MODEL_DESCRIPTION ${xml}
                        RESOURCES ${ARG_RESOURCES})
endfunction()
