# rewind: the instructor's timeline goes back at 6 s to the run as it was
# at 2.5 s, from the snapshots the federation takes (--snapshot-every);
# the craft accelerates over an undulating plain, so pressures, terrain
# pumping, visual point ages and the fan all carry hidden state across
# the snapshot.
format: lcac-scenario 1
name: rewind
description: "accelerating run, rewound at 6 s to 2.5 s"
duration_s: 9
terrain:
  kind: undulation
  amplitude_ft: 0.5
  wavelength_ft: 400
  type: sand
weight:
  gross_weight_lbf: 300000
start:
  mode: trim
controls:
  - {t_s: 0, lift_throttle: 1.0, prop_pitch: [0.0, 0.0]}
  - {t_s: 0.5, lift_throttle: 1.0, prop_pitch: [1.0, 1.0]}
  - {t_s: 2.0, lift_throttle: 0.9, prop_pitch: [0.6, 1.0]}
instructor:
  - {at_s: 6.0, command: rewind, to_s: 2.5}
...
