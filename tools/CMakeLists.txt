# The generated tables of docs/validation.md (scripts/validate.sh): the library that runs the decks
# and writes or checks the tables, and its command line.
seatsim_module(seatsim_validation validation DEPS seatsim_core seatsim_io yaml-cpp)
add_executable(validation_tables validation_tables.cpp)
target_link_libraries(validation_tables PRIVATE seatsim_validation CLI11::CLI11)
target_compile_options(validation_tables PRIVATE -Wall -Wextra)
target_compile_definitions(validation_tables PRIVATE SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# JavaScript of the build (tools/js): three.js, which every report copies into report_assets/ for
# the interactive report's 3-D viewer, and the tests' gltf-validator and puppeteer-core. Installed
# into the build tree by `npm ci` from the committed lock file when package.json or the lock
# changes: neither a run nor a test fetches anything. Without npm (and without the tests) the
# build goes on and the interactive report shows its plots without the 3-D viewer.
if(SEATSIM_BUILD_TESTS)
  find_program(NPM_EXECUTABLE npm REQUIRED)
  find_program(NODE_EXECUTABLE node REQUIRED)
else()
  find_program(NPM_EXECUTABLE npm)
endif()
set(js_dir ${CMAKE_BINARY_DIR}/tools/js)
if(NPM_EXECUTABLE)
  file(MAKE_DIRECTORY ${js_dir})
  add_custom_command(
    OUTPUT ${js_dir}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/js/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/js/package-lock.json ${js_dir}
    COMMAND ${NPM_EXECUTABLE} ci --prefer-offline --no-audit --no-fund --ignore-scripts --loglevel=error
    WORKING_DIRECTORY ${js_dir}
    DEPENDS js/package.json js/package-lock.json
    COMMENT "npm ci: the build's JavaScript (tools/js)")
  add_custom_command(
    OUTPUT ${js_dir}/validate_gltf.mjs
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/js/validate_gltf.mjs ${js_dir}
    DEPENDS js/validate_gltf.mjs)
  add_custom_target(js_tools ALL DEPENDS ${js_dir}/node_modules/.package-lock.json ${js_dir}/validate_gltf.mjs)
  set(SEATSIM_GLTF_VALIDATOR_SCRIPT ${js_dir}/validate_gltf.mjs CACHE INTERNAL "the tests' glTF validator (node SCRIPT FILE)")
endif()
