# Packaging of FMI 2.0 and FMI 3.0 Co-Simulation FMUs.
#
# telecosim_add_fmu(NAME <modelIdentifier> SOURCES <src>... [LINK_LIBRARIES <lib>...]
#                   [RESOURCES <file-or-dir>...] [FMI3_ONLY] [LS_BUS])
#   Builds a component written with the fmu_api framework: its sources define
#   telecosim::fmu::model_info() and create_slave(). From the one variable
#   table it produces both versions:
#     <NAME>            the FMI 2.0 shared library (only fmi2* symbols exported),
#     <NAME>_fmi3       the FMI 3.0 shared library (only fmi3* symbols exported),
#     <NAME>_describe   the build-time generator of both modelDescription.xml,
#     <NAME>_fmu        the target that zips ${TELECOSIM_FMU_DIR}/<NAME>.fmu,
#     <NAME>_fmi3_fmu   the target that zips ${TELECOSIM_FMU_DIR}/fmi3/<NAME>.fmu.
#   FMI3_ONLY skips the FMI 2.0 binary and package (a component that needs
#   Binary or clocks). LS_BUS: the table has a bus terminal; its
#   terminalsAndIcons.xml and FMI-LS-BUS manifest go into the FMI 3.0 package
#   (the generator refuses a mismatch either way).
#
# telecosim_package_fmu(NAME <modelIdentifier> LIBRARY <target> MODEL_DESCRIPTION <xml>
#                       [FMI_VERSION 2|3] [RESOURCES <file-or-dir>...]
#                       [EXTRA_ROOT <dir> EXTRA_ENTRIES <name>... EXTRA_DEPENDS <file>...])
#   Zips any FMU binary with its modelDescription.xml (used directly for FMUs
#   not written with the framework). FMI 3.0 FMUs go to ${TELECOSIM_FMU_DIR}/fmi3,
#   their binary to binaries/x86_64-linux (FMI 2.0: binaries/linux64).
#   EXTRA_ROOT's EXTRA_ENTRIES (e.g. terminalsAndIcons, extra) are copied to
#   the archive's root.
#
# The FMU is also left unpacked in <build>/<dir>/<NAME>.fmu.d (.fmi3.fmu.d) for inspection.

set(TELECOSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus CACHE INTERNAL "Where .fmu files are written")
set(TELECOSIM_FMI2_EXPORTS_MAP ${CMAKE_CURRENT_LIST_DIR}/fmi2_exports.map)
set(TELECOSIM_FMI3_EXPORTS_MAP ${CMAKE_CURRENT_LIST_DIR}/fmi3_exports.map)

function(telecosim_package_fmu)
  cmake_parse_arguments(ARG "" "NAME;LIBRARY;MODEL_DESCRIPTION;FMI_VERSION;EXTRA_ROOT"
                        "RESOURCES;EXTRA_ENTRIES;EXTRA_DEPENDS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_LIBRARY OR NOT ARG_MODEL_DESCRIPTION)
    message(FATAL_ERROR "telecosim_package_fmu: NAME, LIBRARY and MODEL_DESCRIPTION are required")
  endif()
  if(ARG_FMI_VERSION STREQUAL "3")
    set(stage ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.fmi3.fmu.d)
    set(fmu_dir ${TELECOSIM_FMU_DIR}/fmi3)
    set(platform x86_64-linux)
    set(target ${ARG_NAME}_fmi3_fmu)
  elseif(NOT ARG_FMI_VERSION OR ARG_FMI_VERSION STREQUAL "2")
    set(stage ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.fmu.d)
    set(fmu_dir ${TELECOSIM_FMU_DIR})
    set(platform linux64)
    set(target ${ARG_NAME}_fmu)
  else()
    message(FATAL_ERROR "telecosim_package_fmu: FMI_VERSION must be 2 or 3")
  endif()
  set(fmu ${fmu_dir}/${ARG_NAME}.fmu)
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
  set(copy_extra "")
  foreach(entry IN LISTS ARG_EXTRA_ENTRIES)
    list(APPEND copy_extra COMMAND ${CMAKE_COMMAND} -E copy_directory ${ARG_EXTRA_ROOT}/${entry}
         ${stage}/${entry})
  endforeach()
  add_custom_command(
    OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/${platform} ${stage}/resources
            ${fmu_dir}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${ARG_LIBRARY}>
            ${stage}/binaries/${platform}/${ARG_NAME}.so
    COMMAND ${CMAKE_COMMAND} -E copy ${ARG_MODEL_DESCRIPTION} ${stage}/modelDescription.xml
    ${copy_resources}
    ${copy_extra}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip
            modelDescription.xml binaries resources ${ARG_EXTRA_ENTRIES}
    DEPENDS ${ARG_LIBRARY} ${ARG_MODEL_DESCRIPTION} ${resource_files} ${ARG_EXTRA_DEPENDS}
    COMMENT "Packaging ${fmu}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${fmu})
  set_target_properties(${target} PROPERTIES FMU_FILE ${fmu} FMU_DIRECTORY ${stage})
endfunction()

function(telecosim_add_fmu)
  cmake_parse_arguments(ARG "FMI3_ONLY;LS_BUS" "NAME" "SOURCES;LINK_LIBRARIES;RESOURCES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "telecosim_add_fmu: NAME and SOURCES are required")
  endif()
  # The component is compiled once and linked into both the FMU binary and
  # the description generator, so the XML always matches the binary.
  add_library(${ARG_NAME}_model OBJECT ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME}_model PUBLIC telecosim::fmu_framework ${ARG_LINK_LIBRARIES})
  telecosim_warnings(${ARG_NAME}_model)

  if(NOT ARG_FMI3_ONLY)
    add_library(${ARG_NAME} MODULE)
    target_link_libraries(${ARG_NAME} PRIVATE ${ARG_NAME}_model telecosim_fmi2_abi)
    target_link_options(${ARG_NAME} PRIVATE -Wl,--exclude-libs,ALL
                        -Wl,--version-script=${TELECOSIM_FMI2_EXPORTS_MAP})
    set_target_properties(${ARG_NAME} PROPERTIES LINK_DEPENDS ${TELECOSIM_FMI2_EXPORTS_MAP})
    set_target_properties(${ARG_NAME} PROPERTIES PREFIX "" OUTPUT_NAME ${ARG_NAME})
  endif()

  # The FMI 3.0 binary has the same file name (<modelIdentifier>.so) in its own directory.
  add_library(${ARG_NAME}_fmi3 MODULE)
  target_link_libraries(${ARG_NAME}_fmi3 PRIVATE ${ARG_NAME}_model telecosim_fmi3_abi)
  target_link_options(${ARG_NAME}_fmi3 PRIVATE -Wl,--exclude-libs,ALL
                      -Wl,--version-script=${TELECOSIM_FMI3_EXPORTS_MAP})
  set_target_properties(${ARG_NAME}_fmi3 PROPERTIES LINK_DEPENDS ${TELECOSIM_FMI3_EXPORTS_MAP}
                        PREFIX "" OUTPUT_NAME ${ARG_NAME}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmi3)

  add_executable(${ARG_NAME}_describe)
  target_link_libraries(${ARG_NAME}_describe PRIVATE ${ARG_NAME}_model telecosim_describe_main)

  set(xml ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_modelDescription.xml)
  set(xml3 ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_fmi3_modelDescription.xml)
  set(outputs ${xml3})
  set(describe_fmi2 COMMAND ${ARG_NAME}_describe ${xml})
  if(ARG_FMI3_ONLY)
    set(describe_fmi2 "")
  else()
    list(APPEND outputs ${xml})
  endif()
  set(ls_bus_args "")
  set(extra "")
  if(ARG_LS_BUS)
    set(ls_bus_dir ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_ls_bus)
    set(ls_bus_files ${ls_bus_dir}/terminalsAndIcons/terminalsAndIcons.xml
                     ${ls_bus_dir}/extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml)
    list(APPEND outputs ${ls_bus_files})
    set(ls_bus_args --ls-bus ${ls_bus_dir})
    set(extra EXTRA_ROOT ${ls_bus_dir} EXTRA_ENTRIES terminalsAndIcons extra
              EXTRA_DEPENDS ${ls_bus_files})
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    ${describe_fmi2}
    COMMAND ${ARG_NAME}_describe --fmi3 ${ls_bus_args} ${xml3}
    DEPENDS ${ARG_NAME}_describe
    COMMENT "Generating the modelDescription.xml of ${ARG_NAME}"
    VERBATIM)
  if(NOT ARG_FMI3_ONLY)
    telecosim_package_fmu(NAME ${ARG_NAME} LIBRARY ${ARG_NAME} MODEL_DESCRIPTION ${xml}
                          RESOURCES ${ARG_RESOURCES})
  endif()
  telecosim_package_fmu(NAME ${ARG_NAME} LIBRARY ${ARG_NAME}_fmi3 MODEL_DESCRIPTION ${xml3}
                        FMI_VERSION 3 RESOURCES ${ARG_RESOURCES} ${extra})
endfunction()
