description: 'one 21 m town02 route, no traffic: a tiny study evaluation (tests)'
protocol: nocrash
town: town02
density: empty
weathers: [ClearNoon]
seeds: [0]
timeout: nocrash
routes:
- start: {lane: j00_j10_1, pos_m: 8.7}
  goal: {lane: j00_j10_1, pos_m: 30.0}
