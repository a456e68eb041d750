# The study of issue 28: CIL++ with and without the Attention Loss against the expert hours, as the
# paper's low-data regime (its figure of SR, DS, RC and IS against 2-14 h, and its attention maps;
# Porres et al., IV 2024), on two CPU cores.
#
#   sumodrive study results/study/study.yaml [--workers 2] [--backend ray]
#
# run from the repository's root (paths are relative to it). It collects the shared expert
# collection (4 h of town01 busy in the four training weathers, 96 px) into data/study-expert, then
# runs 12 cells: {cilpp, att-loss} x {2, 4} h x training seeds {0, 1, 2}, each one's own expert
# share (the same hours for both methods and every seed), the backbone pretrained on it, trained,
# two DAgger rounds of 0.5 h of its own (its last checkpoint drives, the expert labels, beta 0.25),
# trained again after each on its expert hours and its rounds, and evaluated with evaluation seed =
# training seed on the three suites below. The cells (datasets, checkpoints, run folders; tens of
# GB: the expert collection and its caches alone about 20 GB) go to results/runs/study
# (git-ignored); study.csv, metrics_vs_hours.png and attention.png to this folder. About 60
# core-hours; a killed study goes on where it stopped.
description: CIL++ and CIL++ with the Attention Loss against the expert hours (issue 28)
out: results/study
cells: results/runs/study
expert:
  data: data/study-expert
  town: town01
  density: busy
  weathers: [ClearNoon, WetNoon, HardRainNoon, ClearSunset]
  hours: 4
  seed: 0
  noise_injection: 0.05
  image_size: 96
  max_episode_s: 240
  subset_seed: 0
weather_sets:
  training: [ClearNoon, WetNoon, HardRainNoon, ClearSunset]
recipes:
  dagger:
    # sumodrive train --preset cpu --method M --seed S --augment --backbone-weights <the cell's pretraining>
    preset: cpu
    epochs: 12
    augment: true
    pretrain: {epochs: 8}
    # sumodrive collect ... --driver <the cell's last checkpoint> --beta 0.25 --round k, then train again
    rounds:
      - {hours: 0.5, beta: 0.25}
      - {hours: 0.5, beta: 0.25}
    checkpoint: best
grid:
  method: [cilpp, att-loss]
  hours: [2, 4]
  weathers: [training]
  att_weight: [10]
  seed: [0, 1, 2]
  recipe: [dagger]
evaluate:
  seeds: train
  scoring: lb1
  suites:
    - {name: town02-busy-newweather, suite: nocrash-town02-busy-newweather}
    - {name: town02-busy, suite: nocrash-town02-busy, weathers: [ClearNoon, HardRainNoon]}
    - {name: town01-busy-newweather, suite: nocrash-town01-busy-newweather}
resources:
  threads: 1
  collect_workers: 2
  eval_workers: 2
  loader_workers: 1
  keep_caches: false   # a cell's round caches (~4 GB per hour at 96 px) go once it is trained
