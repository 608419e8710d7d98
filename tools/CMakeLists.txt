# The generated tables of docs/validation.md (scripts/validate.sh): the library that writes and
# checks them.
seatsim_module(seatsim_validation validation DEPS seatsim_core yaml-cpp)
