# The recorder federate: every topic into a SQLite file, and the run's CSV
# (the columns of lcac-sim) assembled from it.  Included by
# federates/CMakeLists.txt.
find_package(SQLite3 REQUIRED)
lcac_federate(recorder recorder/rec_schema.c recorder/rec_row.c recorder/rec_read.c
  recorder/rec_export.c recorder/rec_refused.c)
# lcac_simlib: the recorder writes lcac-sim's CSV (sim.h, csv.c).
target_link_libraries(lcac_fed_recorder PUBLIC SQLite::SQLite3 lcac_simlib)
