# The tiny grid that tests/harness/study/test_study.py runs end to end: cilpp and att-loss on
# 0.002 h of a 0.003 h expert collection (town01, regular traffic, ClearNoon, 48 px), the tests'
# tiny network, the pretraining, six epochs, one on-policy round and two epochs after it, evaluated
# on one short route (tiny_suite.yaml). Paths are relative to the folder the study runs in; the
# test copies this file and tiny_suite.yaml there.
description: the tests' tiny grid
out: study
cells: cells
expert:
  data: expert
  town: town01
  density: regular
  weathers: [ClearNoon]
  hours: 0.003
  seed: 1
  image_size: 48
  max_episode_s: 3.6
recipes:
  tiny:
    preset: cpu
    epochs: 6
    augment: true
    image_size: 48
    model: {backbone_width: 8, d_model: 32, n_layers: 2, n_heads: 2, ffn_dim: 64, mlp_dims: [32]}
    train: {batch_size: 8, frame_stride: 1, standstill_keep: 1.0, lr: 0.001, precision: fp32, channels_last: false}
    pretrain: {epochs: 1, batch_size: 8, frame_stride: 2}
    rounds:
      - {hours: 0.001, beta: 0.5, epochs: 2}
    segment_s: 0.5
grid:
  method: [cilpp, att-loss]
  hours: [0.002]
  seed: [0]
  recipe: [tiny]
evaluate:
  seeds: train
  suites:
    - {name: tiny, suite: tiny_suite.yaml}
resources:
  threads: 1
  eval_workers: 0
