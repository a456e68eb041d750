# The study of issue 28: CIL++ with and without the Attention Loss against the expert hours, as the
# paper's low-data regime (its figure of SR, DS, RC and IS against 2-14 h, and its attention maps;
# Porres et al., IV 2024), on two CPU cores.
#
#   sumodrive study results/study/study.yaml [--workers 2] [--backend ray]
#
# run from the repository's root (paths are relative to it). It collects the shared expert
# collection (4 h of town01 busy in the four training weathers, 96 px) into data/study-expert, then
# runs 10 cells, in this order: {cilpp, att-loss} x 2 h x training seeds {0, 1, 2} (the 2 h claims
# with three runs each come first), the same at 4 h with seed 0 (the budget's cut, below), and seed 0
# of both 2 h cells without the pretrained encoder. Each cell: its own expert share (the same hours for both
# methods and every seed), the backbone pretrained on it, trained, then the recipe issue 25
# shipped (results/unseen-weather/README.md, policy A5): five DAgger rounds of its own (1, 0.5, 1,
# 1 and 1 h; its last checkpoint drives, the expert labels, beta 0.25), 6 epochs warm-started from
# the last checkpoint after each of the first four, and after the fifth 12 epochs afresh from the
# pretrained encoder on all its hours; evaluated with evaluation seed = training seed on the three
# suites below. The cells (datasets, checkpoints, run folders; tens of GB: the expert collection
# and its caches alone about 20 GB) go to results/runs/study (git-ignored); study.csv, summary.csv,
# checkpoints/, metrics_vs_hours.png, attention.png and the cells' ledger (ledger/: each finished step's
# marker and checkpoint, the training in progress after each epoch) to this folder. A killed study goes
# on where it stopped; on another machine, from this folder as git holds it (the ledger).
#
# The budget (issue 28: the 12 trainings in about 60 core-hours, else cut the 4 h cells' seeds
# first). Measured on the first two cells, side by side on the two cores: pretraining 29 min (with
# the caches of the 2 h share), a training epoch 99 s per hour of data (200 s on 2.02 h, 75
# samples/s). With the recipe's epochs on its growing data (12 x 2 h, 6 x 3, 3.5, 4.5 and 5.5 h, 12 x
# 6.5 h), its rounds (4.5 h driven, ~0.75 core-hours) and its 150 evaluation episodes (~1.2), a 2 h
# cell is ~8.0 core-hours and a 4 h cell ~11.1: the 12 trainings ~115 core-hours, twice the budget.
# So the 4 h cells' seeds 1 and 2 are cut (the issue's order): 8 trainings ~70 core-hours, and the
# encoder question's two cells ~15 more. The cut grid, for whoever has the cores:
#   - {method: [cilpp, att-loss], hours: [4], weathers: [training], att_weight: [10], seed: [1, 2],
#      recipe: [dagger5]}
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
  dagger5:
    # sumodrive train --preset cpu --method M --seed S --augment --backbone-weights <the cell's pretraining>
    preset: cpu
    epochs: 12
    augment: true
    pretrain: {epochs: 8}
    # sumodrive collect ... --driver <the cell's last checkpoint> --beta 0.25 --round k, then train again
    rounds:
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 0.5, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 12, warm_start: false}
    checkpoint: best
  dagger5-scratch:
    # the same without the pretrained encoder: does the encoder change the Attention Loss's effect?
    preset: cpu
    epochs: 12
    augment: true
    rounds:
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 0.5, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 6, warm_start: true}
      - {hours: 1.0, beta: 0.25, epochs: 12, warm_start: false}
    checkpoint: best
grid:
  - {method: [cilpp, att-loss], hours: [2], weathers: [training], att_weight: [10], seed: [0], recipe: [dagger5]}
  - {method: [cilpp, att-loss], hours: [2], weathers: [training], att_weight: [10], seed: [1, 2], recipe: [dagger5]}
  - {method: [cilpp, att-loss], hours: [4], weathers: [training], att_weight: [10], seed: [0], recipe: [dagger5]}
  - {method: [cilpp, att-loss], hours: [2], weathers: [training], att_weight: [10], seed: [0],
     recipe: [dagger5-scratch]}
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
  keep_round_images: false   # and its rounds' images (~2.8 GB per hour): 14 cells x 4.5 h would not fit on disk
