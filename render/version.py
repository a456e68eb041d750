"""The renderer's appearance version, recorded by datasets and checkpoints.

Bump ``APPEARANCE_VERSION`` whenever the look of rendered images changes (geometry, textures,
lighting, weather): a policy trained on one appearance refuses to drive on another.
"""

#: 1: per-pixel procedural shading. 2: baked face records, texture and cloud tiles, an analytic sky
#: and fog, a vectorised pixel loop (issue 13).
APPEARANCE_VERSION = 2
