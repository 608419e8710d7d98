file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(seatsim ${app_sources})
target_link_libraries(seatsim PRIVATE seatsim_deck seatsim_solver seatsim_io seatsim_render seatsim_report seatsim_study seatsim_study_report CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_include_directories(seatsim PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_options(seatsim PRIVATE -Wall -Wextra)
target_compile_definitions(seatsim PRIVATE SEATSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
