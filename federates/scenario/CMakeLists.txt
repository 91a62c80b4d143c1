# The scenario federate (federates/README.md): library lcac_fed_scenario, program lcac-scenario.
# The instructor's commands (instructor.c) and the federate's own options
# (scenario_options.c) are part of it.
lcac_federate(scenario scenario/instructor.c scenario/scenario_options.c)
