# The study report: a design study's table, envelope, plots and fits as report/ documents. Apart
# from report/ so that report/ reads only sim/core types and sim/ never sees report/.
seatsim_module(seatsim_study_report . DEPS seatsim_report seatsim_study)
