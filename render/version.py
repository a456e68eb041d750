"""The renderer's appearance version, recorded by datasets and checkpoints.

Bump ``APPEARANCE_VERSION`` whenever the look of rendered images changes (geometry, textures,
lighting, weather): a policy trained on one appearance refuses to drive on another.
"""

APPEARANCE_VERSION = 1
