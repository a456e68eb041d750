"""The on-disk format of a ``sumodrive collect`` dataset, shared by its writer
(``harness.data.collect``) and its reader (``model.dataset``).

Layout (``DATA/``)::

    manifest.json                       totals (frames, hours) overall and per town / weather /
                                        density, seeds, code and appearance versions
    episodes/<town>_<weather>_<density>_s<seed>_e<index>/
        episode.json                    the episode's conditions, route, frames, end reason
        frames.csv                      one measurement row per frame (FRAME_COLUMNS)
        rgb_<cam>_<frame:05d>.png       (H, W, 3) uint8 RGB colour PNG
        seg_<cam>_<frame:05d>.png       (H, W) uint8 CARLA label ids, 8-bit grey PNG
        depth_<cam>_<frame:05d>.png     (H, W) uint16 depth in centimetres, 16-bit grey PNG

Why these formats: PNG is lossless, so masks rebuilt from the files equal the ones from the
renderer's arrays. Label maps are mostly flat regions and compress to ~1 kB. Depth as 16-bit
centimetres (0 .. 655.34 m, 65535 = farther or sky) keeps 1 cm resolution where the saliency
threshold acts (20 / 40 m) at a third of CARLA's 24-bit RGB encoding and compresses better than
float32 ``.npy``. Per-frame files (rather than packed arrays) let a collection be inspected with
an image viewer and written incrementally; the training loader never reads them per sample: it
reads the pre-decoded memory-mapped cache of ``model.dataset``.

An episode is complete once its folder holds ``episode.json`` (it is written last, into a
``.tmp-<name>`` folder that is then renamed into place).

An entry of ``episodes/`` may be a symbolic link to an episode folder of another collection (a
``sumodrive study`` cell's share of the shared expert collection): it reads as an episode of this
dataset, and its training caches lie in the collection that holds its files (:func:`episode_home`),
shared by every dataset that links it.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from sumodrive.harness.core.atomic import named
from sumodrive.harness.core.config import STEP_S
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import MODALITIES as RENDERED
from sumodrive.harness.core.types import default_rig

FORMAT_NAME = "sumodrive-expert-data"
FORMAT_VERSION = 1
FPS = int(round(1.0 / STEP_S))  # [Hz] one frame per simulation step
CAMERAS = tuple(c.name for c in default_rig())  # left, central, right
MODALITIES = RENDERED  # every modality the renderer draws is recorded
EPISODES_DIR = "episodes"
EPISODE_META = "episode.json"
FRAMES_TABLE = "frames.csv"
MANIFEST = "manifest.json"
DEPTH_UNITS_PER_M = 100.0  # depth PNGs hold centimetres
DEPTH_PNG_MAX = 65535  # uint16 value for "at least 655.35 m" (sky)
SKY_DEPTH_M = 1000.0  # [m] what DEPTH_PNG_MAX decodes to: the renderer's sky depth
DEPTH_ENCODING = "uint16 PNG, centimetres, 65535 = >= 655.35 m or sky"

#: Columns of ``frames.csv``, in order. ``steer``/``throttle``/``brake`` are the expert's clean
#: control (the label), ``acceleration`` = throttle if throttle > 0 else -brake; ``exec_*`` is what
#: the ego executed (on expert-driven frames it differs from the label only where ``noise`` = 1);
#: x/y/heading are the ego's centre in the world frame before the control is applied; ``driver``
#: says who chose the executed control: ``expert`` or ``policy`` (on-policy collection). Tables
#: written before the ``driver`` column existed read as expert-driven (``frame_drivers``).
FRAME_COLUMNS = (
    "town", "weather", "density", "episode", "frame", "time_s", "speed_mps", "command",
    "steer", "throttle", "brake", "acceleration", "x_m", "y_m", "heading_rad", "noise",
    "exec_steer", "exec_throttle", "exec_brake", "driver",
)  # fmt: skip
DRIVER_EXPERT, DRIVER_POLICY = "expert", "policy"


def frame_drivers(table) -> np.ndarray:
    """(N,) bool, True where the policy drove, of a ``frames.csv`` read into a pandas table (a
    table without the ``driver`` column is expert-driven throughout)."""
    if "driver" not in table.columns:
        return np.zeros(len(table), dtype=bool)
    return (table["driver"] == DRIVER_POLICY).to_numpy()


def episode_name(town: str, weather: str, density: str, seed: int, index: int, round_: int = 0) -> str:
    """``<town>_<weather>_<density>_s<seed>_e<index>``, with ``_r<round>`` before ``_e`` for an
    on-policy round (round 0 is the expert's data)."""
    tag = f"_r{round_}" if round_ else ""
    return f"{town}_{weather}_{density}_s{seed}{tag}_e{index}"


def frame_file(modality: str, camera: str, frame: int) -> str:
    """File name of one image of an episode folder."""
    return f"{modality}_{camera}_{frame:05d}.png"


def encode_depth_cm(depth_m: np.ndarray) -> np.ndarray:
    """(H, W) float metres -> (H, W) uint16 centimetres; >= 655.35 m, inf and NaN -> 65535."""
    d = np.nan_to_num(np.asarray(depth_m, dtype=np.float64), nan=np.inf, posinf=np.inf) * DEPTH_UNITS_PER_M
    return np.clip(np.rint(d), 0, DEPTH_PNG_MAX).astype(np.uint16)


def decode_depth_cm(depth_cm: np.ndarray) -> np.ndarray:
    """Inverse of :func:`encode_depth_cm`: uint16 centimetres -> float32 metres (65535 -> 1000 m,
    the renderer's sky depth)."""
    d = np.asarray(depth_cm).astype(np.float32) / np.float32(DEPTH_UNITS_PER_M)
    d[np.asarray(depth_cm) == DEPTH_PNG_MAX] = SKY_DEPTH_M
    return d


def write_png(path: Path, image: np.ndarray) -> None:
    """One frame image into an episode's ``.tmp-`` folder (renamed into place once complete, so no
    per-file atomic write); a failed write (a full disk) raises the ``OSError`` that names it."""
    import cv2

    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise SumodriveError(f"cannot encode {path} as PNG (array {image.shape} {image.dtype})")
    try:
        with open(path, "wb") as f:
            f.write(buf.tobytes())
    except OSError as exc:
        raise named(exc, path) from None


def write_frame_images(folder: Path, frame: int, frames: dict) -> None:
    """Write one frame's ``frames[camera][modality]`` arrays (the renderer's output)."""
    for cam in CAMERAS:
        f = frames[cam]
        write_png(folder / frame_file("rgb", cam, frame), np.ascontiguousarray(f["rgb"][:, :, ::-1]))
        write_png(folder / frame_file("seg", cam, frame), np.asarray(f["seg"], dtype=np.uint8))
        write_png(folder / frame_file("depth", cam, frame), encode_depth_cm(f["depth"]))


def read_frame_images(folder: Path, frame: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One frame's images as written by :func:`write_frame_images`: RGB (K, H, W, 3) uint8,
    labels (K, H, W) uint8, depth (K, H, W) float32 metres, cameras in ``CAMERAS`` order."""
    import cv2

    def read(name: str, flags: int) -> np.ndarray:
        img = cv2.imread(str(Path(folder) / name), flags)
        if img is None:
            raise SumodriveError(
                f"cannot read {Path(folder) / name}; the collection is damaged: re-collect that episode"
            )
        return img

    rgb, seg, depth = [], [], []
    for cam in CAMERAS:
        rgb.append(read(frame_file("rgb", cam, frame), cv2.IMREAD_COLOR)[:, :, ::-1])
        seg.append(read(frame_file("seg", cam, frame), cv2.IMREAD_UNCHANGED))
        depth.append(decode_depth_cm(read(frame_file("depth", cam, frame), cv2.IMREAD_UNCHANGED)))
    return np.stack(rgb), np.stack(seg), np.stack(depth)


def episode_home(folder: str | os.PathLike) -> Path:
    """The dataset folder that holds the files of the episode at ``folder`` (``DATA/episodes/<name>``):
    ``DATA`` itself, or, where the episode folder is a symbolic link, the collection it links to."""
    return Path(os.path.realpath(folder)).parent.parent


def read_episode_meta(folder: Path) -> dict | None:
    """A complete episode's ``episode.json``, or None if absent."""
    p = Path(folder) / EPISODE_META
    if not p.is_file():
        return None
    return json.loads(p.read_text())
