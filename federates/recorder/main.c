/*
 * lcac-recorder - the recorder federate (recorder.h): every topic into a
 * SQLite file, and the run's CSV.  Its own options are taken out of argv
 * here; the rest are the federate runtime's common options.
 *
 *   lcac-recorder [--db FILE] [--csv FILE] [common options]
 *   lcac-recorder --export DB --csv FILE [--craft ID]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_args.h"
#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "recorder.h"

static const char extra_usage[] =
    "Recorder options:\n"
    "  --db FILE               the SQLite recording (default lcac-recording.sqlite)\n"
    "  --csv FILE              the run's CSV, lcac-sim's columns (default lcac-recorder.csv)\n"
    "  --export DB             no federation: rebuild the CSV (--csv) from the recording DB\n"
    "It finishes when it holds every frame of the scenario, or when no sample came\n"
    "for --timeout seconds.\n";

int main(int argc, char **argv)
{
    const char *db = "lcac-recording.sqlite", *csv = "lcac-recorder.csv", *export_db = NULL;
    static const char *const names[] = {"--db", "--csv", "--export"};
    const char **values[] = {&db, &csv, &export_db};
    int given_csv = 0;
    for (int i = 0; i < 3; i++) {
        const int t = lcac_fed_take_option(&argc, argv, names[i], values[i]);
        if (t < 0) {
            return lcac_usage_error(argv[0], "option '%s' needs a value", names[i]);
        }
        if (i == 1 && t > 0)
            given_csv = 1;
    }
    lcac_fed_options o;
    const int args = lcac_fed_parse_args(argc, argv, "recorder", extra_usage, &o);
    if (args != 0)
        return args > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    char err[512];
    if (export_db) {
        if (!given_csv) {
            return lcac_usage_error(argv[0], "--export needs --csv FILE");
        }
        const long long rows = lcac_recorder_export(export_db, o.craft_id, csv, err, sizeof err);
        if (rows < 0) {
            lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
            return LCAC_EXIT_INPUT; /* the recording could not be read */
        }
        lcac_fed_log_options(&o, LCAC_LOG_INFO, "%lld rows from %s -> %s", rows, export_db, csv);
        return LCAC_EXIT_OK;
    }
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    lcac_fed_install_signals();
    const lcac_recorder_files files = {db, csv, 0};
    if (lcac_recorder_run(&o, &files, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
