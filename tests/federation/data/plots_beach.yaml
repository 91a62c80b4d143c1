# The start of the beach scenario, short enough for a test of the plots:
# from the wet sand the craft accelerates north up the beach on the
# built-in beach database (beach.ltdb and beach.features, not beside this
# file, so the built-in copies), over the log of the beach scenario.
# Its track is long and thin (a few hundred ft north, under a foot east),
# the case a map at one scale both ways must still show.
format: lcac-scenario 1
name: plots_beach
description: "the beach run's first 20 s: up the wet sand, over a log"
duration_s: 20
terrain:
  kind: database
  file: beach.ltdb
  features_file: beach.features
features:
  - {north_ft: 150, east_ft: -30, radius_ft: 1.0, height_ft: 2.0, type: 1, count: 31, step_east_ft: 2.0}
weight:
  gross_weight_lbf: 300000
start:
  mode: trim
  north_ft: 75
controls:
  - {t_s: 0, lift_throttle: 1.0, prop_pitch: [0.0, 0.0]}
  - {t_s: 2, lift_throttle: 1.0, prop_pitch: [1.0, 1.0]}
pilot:
  heading_hold_deg: 0
  track_hold: true
...
