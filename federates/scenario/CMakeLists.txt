# The scenario federate (federates/README.md): library lcac_fed_scenario, program lcac-scenario.
# The instructor's commands (instructor.c) are part of it.
lcac_federate(scenario scenario/instructor.c)
