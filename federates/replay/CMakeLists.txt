# The replay federate: a recording republished in an exercise of its own,
# with a recorder hosted beside it for --out.  Included by
# federates/CMakeLists.txt.
lcac_federate(replay replay/replay_tape.c replay/replay_pace.c replay/replay_control.c
  replay/replay_out.c)
# lcac_fed_recorder: the recording's reading layer (rec_read.h) and the
# recorder hosted for --out.
target_link_libraries(lcac_fed_replay PUBLIC lcac_fed_recorder Threads::Threads)
