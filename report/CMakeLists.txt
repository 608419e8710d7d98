# Recording + criteria + frames -> report.html, report.pdf, summary.json, junit.xml. Reads only sim/core types.
# SEATSIM_JS_MODULES_DIR: where the build's `npm ci` (tools/CMakeLists.txt) puts three.js, which each
# report copies into its report_assets/ for the 3-D viewer.
seatsim_module(seatsim_report . DEPS seatsim_core PkgConfig::CAIRO mstch::mstch nlohmann_json::nlohmann_json PNG::PNG
               DEFINES SEATSIM_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates"
                       SEATSIM_JS_MODULES_DIR="${CMAKE_BINARY_DIR}/tools/js/node_modules")
