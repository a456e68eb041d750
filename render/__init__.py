"""The software renderer (layer 2): static scene, actors, rasterizer, shading, cameras, image IO."""

from sumodrive.render.jit import configure

configure()
