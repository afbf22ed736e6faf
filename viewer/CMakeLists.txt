# The viewer's JavaScript bundles (viewer/dist/viewer.js and viewer-3d.js), which `carrot view`
# inlines into each page: npm installs the pinned packages of package-lock.json, esbuild bundles src/.
find_program(CARROT_NODE node REQUIRED)
find_program(CARROT_NPM npm REQUIRED)
set(VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${VIEWER_DIR}/src/*.js ${VIEWER_DIR}/src/*.css)

add_custom_command(
  OUTPUT ${VIEWER_DIR}/node_modules/.package-lock.json
  COMMAND ${CARROT_NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${VIEWER_DIR}/package.json ${VIEWER_DIR}/package-lock.json
  WORKING_DIRECTORY ${VIEWER_DIR}
  COMMENT "npm ci (the viewer's pinned packages)")
add_custom_command(
  OUTPUT ${VIEWER_DIR}/dist/viewer.js ${VIEWER_DIR}/dist/viewer-3d.js
  COMMAND ${CARROT_NODE} build.mjs
  DEPENDS ${VIEWER_DIR}/node_modules/.package-lock.json ${VIEWER_DIR}/build.mjs ${VIEWER_SOURCES}
  WORKING_DIRECTORY ${VIEWER_DIR}
  COMMENT "Bundling the viewer (esbuild)")
add_custom_target(viewer_bundle ALL DEPENDS ${VIEWER_DIR}/dist/viewer.js)
