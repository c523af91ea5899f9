# The browser view: the viewer's JavaScript (src/, bundled with esbuild from
# the npm packages pinned by package-lock.json) and the C++ that writes a
# page around it and serves it live.
find_program(TELECOSIM_NODE node)
if(NOT TELECOSIM_NODE OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild)
  message(FATAL_ERROR "web/: node and web/node_modules are needed to bundle the viewer; "
                      "scripts/install-deps.sh installs both (nodejs from Debian, npm ci)")
endif()

set(TELECOSIM_VIEW_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/viewer.js)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${TELECOSIM_VIEW_BUNDLE}
  COMMAND ${TELECOSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${TELECOSIM_VIEW_BUNDLE}
  DEPENDS ${viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling the viewer (esbuild)"
  VERBATIM)
add_custom_target(telecosim_view_bundle DEPENDS ${TELECOSIM_VIEW_BUNDLE})

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

add_library(telecosim_view STATIC cpp/page.cpp cpp/bundle.cpp cpp/live_server.cpp)
add_library(telecosim::view ALIAS telecosim_view)
add_dependencies(telecosim_view telecosim_view_bundle)
set_source_files_properties(cpp/bundle.cpp PROPERTIES OBJECT_DEPENDS ${TELECOSIM_VIEW_BUNDLE})
target_compile_definitions(telecosim_view PRIVATE TELECOSIM_VIEW_BUNDLE="${TELECOSIM_VIEW_BUNDLE}")
target_include_directories(telecosim_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_view PUBLIC telecosim::master
                                     PRIVATE telecosim::plant telecosim::axis_contract
                                             PkgConfig::HTTPLIB)
telecosim_warnings(telecosim_view)

# `telecosim view` and `run --live` (the CLI is defined in master/).
target_link_libraries(telecosim PRIVATE telecosim::view)
