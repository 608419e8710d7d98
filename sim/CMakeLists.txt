# The solver side. Nothing here includes a render/ or report/ header; only sim/deck includes YAML.
# deck (YAML parser) -> spec (plain structs, SI) -> solver (model, state, step) -> core::Recording.
seatsim_module(seatsim_core       core       DEPS Eigen3::Eigen OpenSSL::Crypto)
seatsim_module(seatsim_spec       spec       DEPS seatsim_core)
seatsim_module(seatsim_multibody  multibody  DEPS seatsim_core)
seatsim_module(seatsim_fe         fe         DEPS seatsim_core)
seatsim_module(seatsim_contact    contact    DEPS seatsim_core assimp::assimp ZLIB::ZLIB)
seatsim_module(seatsim_restraint  restraint  DEPS seatsim_core seatsim_contact)
seatsim_module(seatsim_pulse      pulse      DEPS seatsim_core)
seatsim_module(seatsim_occupant   occupant   DEPS seatsim_core seatsim_multibody seatsim_contact)
seatsim_module(seatsim_airbag     airbag     DEPS seatsim_core seatsim_contact)
seatsim_module(seatsim_criteria   criteria   DEPS seatsim_core)
seatsim_module(seatsim_testdata   testdata   DEPS seatsim_core seatsim_criteria libcsv::libcsv)
seatsim_module(seatsim_solver     solver     DEPS seatsim_core seatsim_spec seatsim_multibody seatsim_fe seatsim_contact
                                                  seatsim_restraint seatsim_pulse seatsim_occupant seatsim_criteria seatsim_airbag
                                                  seatsim_testdata)
seatsim_module(seatsim_io         io         DEPS seatsim_core nlohmann_json::nlohmann_json)
seatsim_module(seatsim_deck       deck       DEPS seatsim_spec seatsim_criteria seatsim_airbag yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto
                                             DEFINES SEATSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Design studies (docs/studies.md): the study file, designs, responses read from finished runs and
# their statistics and surfaces. It runs nothing; `seatsim study` (app/) runs the points.
seatsim_module(seatsim_study      study      DEPS seatsim_deck seatsim_io Eigen3::Eigen nlohmann_json::nlohmann_json)
