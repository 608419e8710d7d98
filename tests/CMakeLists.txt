# One test executable per folder; each folder mirrors a module (tests/fe tests sim/fe, ...).
seatsim_test_suite(core       DEPS seatsim_core)
seatsim_test_suite(deck       DEPS seatsim_deck)
seatsim_test_suite(multibody  DEPS seatsim_multibody)
seatsim_test_suite(fe         DEPS seatsim_fe)
seatsim_test_suite(contact    DEPS seatsim_contact)
seatsim_test_suite(restraint  DEPS seatsim_restraint)
seatsim_test_suite(airbag     DEPS seatsim_airbag seatsim_solver seatsim_deck seatsim_io)
seatsim_test_suite(pulse      DEPS seatsim_pulse)
seatsim_test_suite(occupant   DEPS seatsim_occupant seatsim_deck)
seatsim_test_suite(criteria   DEPS seatsim_criteria)
seatsim_test_suite(testdata   DEPS seatsim_testdata seatsim_report)
seatsim_test_suite(io         DEPS seatsim_io)
seatsim_test_suite(solver     DEPS seatsim_solver seatsim_deck seatsim_io)
seatsim_test_suite(render     DEPS seatsim_render)
seatsim_test_suite(report     DEPS seatsim_report)
seatsim_test_suite(samples    DEPS seatsim_solver seatsim_deck seatsim_io seatsim_report TinyGLTF::TinyGLTF)
seatsim_test_suite(app        DEPS seatsim_deck)
seatsim_test_suite(study      DEPS seatsim_study seatsim_study_report)
seatsim_test_suite(validation DEPS seatsim_validation)
# The committed tables of docs/validation.md against fresh runs (label validation_figures): about
# 20 runs of the samples and seat-only decks, so scripts/sanitize.sh leaves them out (its
# sanitized samples tests run the same decks; docs/validation.md, "How the tables are made").
seatsim_test_suite(validation_figures DEPS seatsim_validation)
# Suites that run the seatsim executable get its path.
foreach(suite app study samples solver airbag validation_figures)
  if(TARGET ${suite}_tests)
    add_dependencies(${suite}_tests seatsim)
    target_compile_definitions(${suite}_tests PRIVATE SEATSIM_EXE="$<TARGET_FILE:seatsim>")
  endif()
endforeach()
# Suites that check animation.glb run the Khronos glTF validator, and the interactive report's test
# puppeteer-core (tools/js, installed by npm ci).
foreach(suite render samples)
  add_dependencies(${suite}_tests js_tools)
  target_compile_definitions(${suite}_tests PRIVATE SEATSIM_NODE="${NODE_EXECUTABLE}"
                             SEATSIM_GLTF_VALIDATOR="${SEATSIM_GLTF_VALIDATOR_SCRIPT}"
                             SEATSIM_JS_MODULES="${CMAKE_BINARY_DIR}/tools/js/node_modules")
endforeach()
