# The browser viewer's page template, read by `sipline view DIR`: `npm ci` on the committed
# package-lock.json (three, urdf-loader, uPlot, esbuild, puppeteer-core for the tests) into the
# build tree, then build.mjs bundles src/ with esbuild into one file, sipline-view.html. The
# packages come from the npm registry; nothing is downloaded at run time (the page is offline).
find_program(SIPLINE_NODE NAMES node nodejs)
find_program(SIPLINE_NPM npm)
if(NOT SIPLINE_NODE OR NOT SIPLINE_NPM)
  message(FATAL_ERROR "sipline viewer: node and npm are needed to bundle the page (Debian: apt-get install "
                      "nodejs npm, as scripts/install-deps.sh does), or configure with -DSIPLINE_BUILD_VIEWER=OFF")
endif()

set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
file(MAKE_DIRECTORY ${npm_dir})
set(npm_stamp ${npm_dir}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${SIPLINE_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "viewer: npm ci (viewer/package-lock.json)"
  VERBATIM)

file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
# Written into share/sipline of the build tree, where `sipline view` looks (sip/tools/data_dir.hpp).
set(SIPLINE_VIEWER_PAGE ${PROJECT_BINARY_DIR}/share/sipline/viewer/sipline-view.html)
add_custom_command(
  OUTPUT ${SIPLINE_VIEWER_PAGE}
  COMMAND ${SIPLINE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --node-modules ${npm_dir}/node_modules
          --out ${SIPLINE_VIEWER_PAGE}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${viewer_sources} ${npm_stamp}
  COMMENT "viewer: esbuild bundle -> sipline-view.html"
  VERBATIM)
add_custom_target(sipline_viewer ALL DEPENDS ${SIPLINE_VIEWER_PAGE})
set(SIPLINE_VIEWER_NODE_MODULES ${npm_dir}/node_modules CACHE INTERNAL "node_modules of the viewer (tests)")
install(FILES ${SIPLINE_VIEWER_PAGE} DESTINATION ${CMAKE_INSTALL_DATADIR}/sipline/viewer)
