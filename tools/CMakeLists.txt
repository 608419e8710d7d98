# The generated tables of docs/validation.md (scripts/validate.sh): the library that runs the decks
# and writes or checks the tables, and its command line.
seatsim_module(seatsim_validation validation DEPS seatsim_core seatsim_io yaml-cpp)
add_executable(validation_tables validation_tables.cpp)
target_link_libraries(validation_tables PRIVATE seatsim_validation CLI11::CLI11)
target_compile_options(validation_tables PRIVATE -Wall -Wextra)
target_compile_definitions(validation_tables PRIVATE SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
