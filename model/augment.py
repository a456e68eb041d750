"""Photometric augmentation of the training images: seeded, per sample and camera, on the uint8 cache.

A policy that has seen four weathers learns what they look like; this teaches it to be indifferent
to how the picture is lit, coloured and degraded. Each camera image of a training sample gets its
own draw of generic photometric changes (none is a copy of a test weather), in this order:

* brightness and contrast (±25 %), gamma (0.75-1.35);
* saturation (±35) and hue (±8) in HSV, colour temperature (3500-10000 K, a black-body tint);
* local light: a soft bright or dark gradient or spot (``Illumination``), dark shadow polygons;
* blur (Gaussian or motion, 3-7 px) and Gaussian sensor noise (1-5 % of the range).

The draws come from albumentations (2.0: every one of these is a maintained transform there,
vectorised over the image with OpenCV). Measured on this machine's 96 px cameras
(``benchmarks/data_bench.py``): about 0.6 ms per camera, ~1.8 ms per 3-camera sample, against
a training step of ~10 ms per sample, run in the loader's worker process beside the step.

Determinism: the draw of camera ``k`` of frame ``f`` of episode ``e`` in epoch ``n`` is seeded by
(``seed``, ``n``, crc32(``e``'s name), ``f``, ``k``) alone, so it does not depend on the batch, the
loader's workers or the order; a resumed run draws the same. Validation is never augmented.
"""

from __future__ import annotations

import os
import zlib

import numpy as np

#: Bump when the transforms change (recorded in the checkpoint's metadata).
AUGMENT_VERSION = 1


def _build(seed: int):
    os.environ.setdefault("NO_ALBUMENTATIONS_UPDATE", "1")  # no version check over the network at import
    import albumentations as A
    import cv2

    cv2.setNumThreads(1)  # loader workers share the cores with the training step
    return A.Compose(
        [
            A.RandomBrightnessContrast(brightness_limit=0.25, contrast_limit=0.25, p=0.8),
            A.RandomGamma(gamma_limit=(75, 135), p=0.5),
            A.HueSaturationValue(hue_shift_limit=8, sat_shift_limit=35, val_shift_limit=0, p=0.6),
            A.PlanckianJitter(mode="blackbody", temperature_limit=(3500, 10000), p=0.4),
            A.OneOf([A.Illumination(mode="gaussian", intensity_range=(0.05, 0.2), effect_type="both"),
                     A.Illumination(mode="linear", intensity_range=(0.05, 0.2), effect_type="both")],
                    p=0.4),  # fmt: skip
            A.RandomShadow(shadow_roi=(0.0, 0.3, 1.0, 1.0), num_shadows_limit=(1, 2), shadow_dimension=5,
                           shadow_intensity_range=(0.3, 0.6), p=0.2),  # fmt: skip
            A.OneOf([A.GaussianBlur(blur_limit=(3, 5), sigma_limit=(0.3, 1.2)), A.MotionBlur(blur_limit=(3, 7))],
                    p=0.25),  # fmt: skip
            A.GaussNoise(std_range=(0.01, 0.05), p=0.3),
        ],
        seed=seed,
    )


def draw_seed(seed: int, epoch: int, episode: str, frame: int, camera: int) -> int:
    """The seed of one camera image's draw (see the module docstring)."""
    ss = np.random.SeedSequence([int(seed), int(epoch), zlib.crc32(episode.encode()), int(frame), int(camera)])
    return int(ss.generate_state(1)[0])


class PhotometricAugment:
    """``aug(images, epoch, episode, frame)``: (K, H, W, 3) uint8 -> augmented (K, H, W, 3) uint8.

    Picklable (DataLoader workers): the albumentations pipeline is built lazily in each process."""

    def __init__(self, seed: int = 0) -> None:
        self.seed = int(seed)
        self._compose = None

    def __getstate__(self) -> dict:
        return {"seed": self.seed, "_compose": None}

    def __call__(self, images: np.ndarray, epoch: int, episode: str, frame: int) -> np.ndarray:
        if self._compose is None:
            self._compose = _build(self.seed)
        out = np.empty_like(images)
        for k in range(images.shape[0]):
            self._compose.set_random_seed(draw_seed(self.seed, epoch, episode, frame, k))
            out[k] = self._compose(image=np.ascontiguousarray(images[k]))["image"]
        return out

    def meta(self) -> dict:
        return {"library": "albumentations", "version": _library_version(), "augment_version": AUGMENT_VERSION}


def _library_version() -> str:
    os.environ.setdefault("NO_ALBUMENTATIONS_UPDATE", "1")
    import albumentations

    return albumentations.__version__
