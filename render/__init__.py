"""The software renderer (layer 2): static scene, actors, rasterizer, shading, cameras, image IO."""

from render.simd import prefer_wide_vectors

prefer_wide_vectors()
