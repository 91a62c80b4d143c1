# man_pages.cmake - a man page per program, made by help2man from the
# program's own --help and --version, so the page never drifts from the
# program: PROJECT_BINARY_DIR/share/man/man1/PROGRAM.1, installed under
# share/man/man1.  help2man runs the program by its bare name (found on
# PATH) so that no build-tree path reaches the page.
find_program(LCAC_HELP2MAN help2man REQUIRED)

set(LCAC_MAN_PAGES
  "lcac-sim|the LCAC overland model in one process, no DDS (the reference run)"
  "lcac-terrain|make a terrain database from a DEM or a procedural recipe"
  "lcac-federation|run an LCAC exercise: every federate, one command"
  "lcac-host|run several LCAC federates as threads of one process"
  "lcac-deploy|run one host's share of an LCAC exercise from a manifest"
  "lcac-instructor|the instructor's console: freeze, run, reset, save, restore"
  "lcac-scenario|the scenario and instructor federate: schedule, controls, commands"
  "lcac-weight|the weight and balance federate"
  "lcac-visual|the visual terrain feedback federate: terrain under the craft"
  "lcac-media|the media federate: terrain types and features under the craft"
  "lcac-propulsion|the propulsion federate: lift fans, propellers, rudders, thrusters"
  "lcac-overland|the overland cushion dynamics federate"
  "lcac-motion|the equations of motion federate"
  "lcac-recorder|the recorder federate: SQLite recording and CSV export"
  "lcac-dis|the DIS gateway: Entity State PDUs of every craft over UDP"
  "lcac-entity|the entity view: every craft's EntityState for any DDS reader"
  "lcac-replay|a recording republished on DDS: paced, paused, sought, recorded again")

set(LCAC_MAN_DIR ${PROJECT_BINARY_DIR}/share/man/man1)
set(pages)
foreach(entry IN LISTS LCAC_MAN_PAGES)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 program)
  list(GET fields 1 summary)
  set(page ${LCAC_MAN_DIR}/${program}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${LCAC_MAN_DIR}
    COMMAND ${CMAKE_COMMAND} -E env "PATH=$<TARGET_FILE_DIR:${program}>:$ENV{PATH}"
            ${LCAC_HELP2MAN} --no-info --no-discard-stderr --section=1
            "--source=LCAC overland federation" --name=${summary} --output=${page}
            ${program}
    DEPENDS ${program}
    COMMENT "Writing the man page of ${program}" VERBATIM)
  list(APPEND pages ${page})
endforeach()
add_custom_target(lcac_man_pages ALL DEPENDS ${pages})
install(DIRECTORY ${PROJECT_BINARY_DIR}/share/man/ DESTINATION ${CMAKE_INSTALL_MANDIR})
