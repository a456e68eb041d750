"""Training samples from a ``sumodrive collect`` dataset, read from a pre-decoded cache.

A sample (frame ``f`` of episode ``e``) is a dict of tensors:

* ``images``   (K, 3, H, W) float32, ImageNet-normalised RGB at the model's resolution, cameras
  left, central, right;
* ``speed``    () float32, (speed_mps + 1) / 12;
* ``command``  (n_commands,) float32 one-hot of the CIL++ command (code 1 = column 0);
* ``action``   (2,) float32 (steer, acceleration), the expert's clean control;
* ``target``   (K*h*w,) float32 attention-loss target: the saliency masks resized to the token
  grid by area, flattened camera-major, divided by their sum (all zeros when the masks are empty)
  — from M, or from f(M) when ``noisy=True``;
* ``masks``    (K, H, W) float32 in [0, 1], M or f(M) at the model's resolution (only with
  ``with_masks=True``: the Soft/Hard-Mask baselines);
* ``noise``    () int64, 1 on frames where the collector executed a perturbation;
* ``episode``, ``frame`` () int64: where the sample comes from (index into ``dataset.episodes``).

Decoding nine PNGs and computing f(M) per sample costs tens of ms, more than a 2-core training
step can hide, so the first use of a dataset at a resolution builds a cache, once, per episode and
atomically (``.tmp-<episode>-<pid>`` renamed into place), under
``DATA/cache/<H>x<W>_<h>x<w>/<episode>/``::

    images.npy        (F, K, H, W, 3) uint8    RGB resized by area when the recording differs
    target.npy        (F, K*h*w) float32       attention target from M
    noisy_target.npy  (F, K*h*w) float32       attention target from f(M)     (only for noisy=True)
    masks.npy         (F, K, H, W) uint8       M at the model's resolution, round(255 * fraction)
    noisy_masks.npy   (F, K, H, W) uint8       f(M) at the model's resolution, round(255 * value)  (noisy)
    cache.json        what it was built from (frames.csv digest, mask settings, versions, noisy)

f(M) is most of the build time, so a cache holds it only once a noisy dataset asked for it; a
cache with it also serves clean requests.

An episode's cache lies in the dataset that holds the episode's files (``episode_home``): a
dataset whose ``episodes/<name>`` is a symbolic link to an episode of another collection (a study
cell's share of a shared expert collection, ``harness.study``) reads and builds that episode's
cache in the collection it links to, so every dataset that links the episode shares one cache.

A sample's rows are read with ``os.preadv`` straight into a fresh array, on a descriptor told
``POSIX_FADV_RANDOM`` (``NpyRows``). An epoch's samples lie scattered over hundreds of caches, and a
memory map's page fault reads the block device's whole readahead window around the row (8 MB on
our machines: ~10x the bytes of the rows read cold, ``benchmarks/cache_read_bench.py``), which
fills the page cache with frames nobody asked for once a study's caches outgrow the memory. Each
read opens and closes its file, so no process holds descriptors between samples (DataLoader
workers, thousands of episodes). ``source="png"`` computes the same samples from the PNG files
instead (the baseline of ``benchmarks/data_bench.py``, and a test that both agree).

M is computed at the recorded resolution with the town's depth threshold (``episode.json``), and
f(M) with the per-camera seed ``frame_seed(seed, stream, frame, camera)``.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import torch
from torch.utils.data import Dataset

from sumodrive.harness.core.dataformat import (
    CAMERAS,
    EPISODES_DIR,
    FPS,
    FRAMES_TABLE,
    episode_home,
    read_episode_meta,
    read_frame_images,
)
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.model.cilpp import IMAGENET_MEAN, IMAGENET_STD, normalise_speed
from sumodrive.model.masks import NoiseConfig, area_resize, attention_target, frame_seed, noisy_masks, saliency_masks

CACHE_VERSION = 1  # bump when the cached arrays' recipe changes
CLEAN_FILES = ("images", "target", "masks")
NOISY_FILES = ("noisy_target", "noisy_masks")  # built only for datasets that ask for f(M): it is the slow part
CACHE_FILES = CLEAN_FILES + NOISY_FILES


# ------------------------------------------------------------------ reading rows


class NpyRows:
    """Row ``i`` of a C-ordered ``.npy`` file (``arr[i]``, a fresh writable array), read by one
    ``os.preadv`` with readahead off; the header is parsed once, the file opened for each read."""

    def __init__(self, path: str | os.PathLike) -> None:
        self.path = os.fspath(path)
        head = 4096  # the header, read without readahead too: a worker reads every episode's headers
        while True:
            f = io.BytesIO(self._pread(head, 0))
            try:
                version = np.lib.format.read_magic(f)
                read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                               else np.lib.format.read_array_header_2_0)  # fmt: skip
                shape, fortran, dtype = read_header(f)
                break
            except ValueError:
                if len(f.getvalue()) < head:  # the whole file is there and it is no .npy
                    raise SumodriveError(f"{self.path}: not a .npy file; delete it to rebuild the cache") from None
                head *= 16
        self.offset = f.tell()
        if fortran or dtype.hasobject or not shape:
            raise SumodriveError(f"{self.path}: not a C-ordered numeric array with rows; "
                                 "delete it to rebuild the cache")  # fmt: skip
        self.shape, self.dtype = tuple(shape), np.dtype(dtype)
        self.row_bytes = self.dtype.itemsize * int(np.prod(self.shape[1:], dtype=np.int64))

    def __len__(self) -> int:
        return self.shape[0]

    def __getitem__(self, i: int) -> np.ndarray:
        i = int(i)
        if not 0 <= i < self.shape[0]:
            raise IndexError(f"row {i} of {self.shape[0]} in {self.path}")
        out = np.empty(self.shape[1:], dtype=self.dtype)
        got = self._pread(memoryview(out).cast("B"), self.offset + i * self.row_bytes)
        if got != self.row_bytes:
            raise SumodriveError(f"{self.path}: row {i} is cut short ({got} of {self.row_bytes} bytes); "
                                 "delete the file's cache folder to rebuild it")  # fmt: skip
        return out

    def _pread(self, into: int | memoryview, offset: int) -> bytes | int:
        """``into`` bytes at ``offset`` (bytes, shorter at the end), or read into a buffer (the count)."""
        fd = os.open(self.path, os.O_RDONLY)
        try:
            os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_RANDOM)
            return os.pread(fd, into, offset) if isinstance(into, int) else os.preadv(fd, [into], offset)
        finally:
            os.close(fd)


# ------------------------------------------------------------------ episodes


@dataclass(frozen=True)
class EpisodeRef:
    """One complete recorded episode: its conditions, frame count and where it lies."""

    name: str
    town: str
    weather: str
    density: str
    seed: int
    index: int
    stream: int
    frames: int
    image_size_px: int
    max_depth_m: float
    n_commands: int
    folder: Path
    round: int = 0  # 0: the expert's data; k > 0: on-policy round k

    @property
    def hours(self) -> float:
        return self.frames / FPS / 3600.0


def list_episodes(data_dir: str | os.PathLike) -> list[EpisodeRef]:
    """Every complete episode of a collection, sorted by name."""
    root = Path(data_dir) / EPISODES_DIR
    if not root.is_dir():
        raise SumodriveError(
            f"{data_dir} is not a collection (no {EPISODES_DIR}/ folder); run `sumodrive collect` first"
        )
    out = []
    for p in sorted(root.iterdir()):
        if p.name.startswith("."):
            continue
        m = read_episode_meta(p)  # None: not complete yet (its metadata is written last)
        if m is None:
            continue
        out.append(EpisodeRef(m["name"], m["town"], m["weather"], m["density"], int(m["seed"]), int(m["index"]),
                              int(m["stream"]), int(m["frames"]), int(m["image_size_px"]),
                              float(m["mask_max_depth_m"]), int(m["n_commands"]), p,
                              int(m.get("round", 0))))  # fmt: skip
    return out


def total_hours(episodes: list[EpisodeRef]) -> float:
    return sum(e.frames for e in episodes) / FPS / 3600.0


def select_episodes(
    episodes: list[EpisodeRef],
    towns: tuple[str, ...] | None = None,
    weathers: tuple[str, ...] | None = None,
    densities: tuple[str, ...] | None = None,
    hours: float | None = None,
    seed: int = 0,
) -> list[EpisodeRef]:
    """Episodes of the given towns / weathers / densities (None = any); with ``hours``, a seeded
    random choice of whole episodes whose total is at least ``hours`` and less than ``hours`` plus
    the last one chosen. With several rounds (expert data and on-policy rounds) each round gives
    its share of ``hours`` in proportion to its frames, drawn on its own, so the subset keeps the
    mixture. Returned sorted by name."""
    chosen = [
        e
        for e in sorted(episodes, key=lambda e: e.name)
        if (towns is None or e.town in towns)
        and (weathers is None or e.weather in weathers)
        and (densities is None or e.density in densities)
    ]
    if not chosen:
        raise SumodriveError(
            f"no episode matches towns={towns} weathers={weathers} densities={densities}; "
            f"the collection has weathers {sorted({e.weather for e in episodes})}, "
            f"towns {sorted({e.town for e in episodes})}, densities {sorted({e.density for e in episodes})}"
        )
    if hours is None:
        return chosen
    want = int(round(hours * 3600.0 * FPS))
    have = sum(e.frames for e in chosen)
    if want > have:
        raise SumodriveError(
            f"asked for {hours} h but the matching episodes hold only {have / FPS / 3600.0:.4f} h; "
            f"ask for less or collect more"
        )
    rounds = sorted({e.round for e in chosen})
    if len(rounds) == 1:
        return _pick(chosen, want, np.random.default_rng(seed))
    picked = []
    for r in rounds:
        mine = [e for e in chosen if e.round == r]
        share = int(round(want * sum(e.frames for e in mine) / have))
        picked += _pick(mine, share, np.random.default_rng([seed, r]))
    return sorted(picked, key=lambda e: e.name)


def _pick(episodes: list[EpisodeRef], want: int, rng: np.random.Generator) -> list[EpisodeRef]:
    """Whole episodes in a seeded random order until they hold at least ``want`` frames."""
    picked, total = [], 0
    for i in rng.permutation(len(episodes)):
        if total >= want:
            break
        picked.append(episodes[int(i)])
        total += episodes[int(i)].frames
    return sorted(picked, key=lambda e: e.name)


def split_episodes(
    episodes: list[EpisodeRef], val_fraction: float = 0.1, seed: int = 0
) -> tuple[list[EpisodeRef], list[EpisodeRef]]:
    """(train, validation) by whole episodes: a seeded shuffle, ``round(val_fraction * n)``
    episodes (at least one when there are two or more) for validation."""
    if not 0.0 <= val_fraction < 1.0:
        raise SumodriveError(f"val_fraction must be in [0, 1), got {val_fraction}")
    eps = sorted(episodes, key=lambda e: e.name)
    n_val = int(round(val_fraction * len(eps)))
    if val_fraction > 0 and len(eps) >= 2:
        n_val = max(n_val, 1)
    n_val = min(n_val, len(eps) - 1) if eps else 0
    order = np.random.default_rng(seed).permutation(len(eps))
    val_idx = set(int(i) for i in order[:n_val])
    train = [e for i, e in enumerate(eps) if i not in val_idx]
    val = [e for i, e in enumerate(eps) if i in val_idx]
    return train, val


# ------------------------------------------------------------------ one frame from the PNGs


def read_frame_pngs(ep: EpisodeRef, frame: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The recorded frame (``harness.core.dataformat.read_frame_images``): rgb (K, H0, W0, 3) uint8,
    seg (K, H0, W0) uint8, depth (K, H0, W0) float32 metres (``DEPTH_PNG_MAX``, i.e. sky and
    >= 655.35 m, reads as ``SKY_DEPTH_M``)."""
    return read_frame_images(ep.folder, frame)


def frame_masks(ep: EpisodeRef, frame: int, noisy: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """A recorded frame's rgb (K, H0, W0, 3) uint8, M (K, H0, W0) bool and f(M) (K, H0, W0)
    float32 in [0, 1] (``None`` unless ``noisy``), at the recorded resolution."""
    rgb, seg, depth = read_frame_pngs(ep, frame)
    m = saliency_masks(seg, depth, max_depth_m=ep.max_depth_m)
    if not noisy:
        return rgb, m, None
    seeds = [frame_seed(ep.seed, ep.stream, frame, k) for k in range(len(CAMERAS))]
    return rgb, m, noisy_masks(m, seg, depth, seeds, NoiseConfig())


def frame_arrays(ep: EpisodeRef, frame: int, image_size: tuple[int, int], grid: tuple[int, int],
                 noisy: bool = True) -> dict:  # fmt: skip
    """Everything the cache holds for one frame, computed from its PNGs (shapes as in
    the module docstring, without the leading F); the f(M) arrays only when ``noisy``."""
    rgb, m, fm = frame_masks(ep, frame, noisy)
    h, w = image_size
    if rgb.shape[1:3] != (h, w):
        rgb = np.stack([cv2.resize(x, (w, h), interpolation=cv2.INTER_AREA) for x in rgb])
    out = {
        "images": np.ascontiguousarray(rgb),
        "target": attention_target(m, grid),
        "masks": _quantise(m if m.shape[1:] == (h, w) else area_resize(m, (h, w))),
    }
    if noisy:
        out["noisy_target"] = attention_target(fm, grid)
        out["noisy_masks"] = _quantise(fm if fm.shape[1:] == (h, w) else area_resize(fm, (h, w)))
    return out


def _quantise(x: np.ndarray) -> np.ndarray:
    return np.rint(np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0) * 255.0).astype(np.uint8)


# ------------------------------------------------------------------ the cache


def cache_root(data_dir: str | os.PathLike, image_size: tuple[int, int], grid: tuple[int, int]) -> Path:
    return Path(data_dir) / "cache" / f"{image_size[0]}x{image_size[1]}_{grid[0]}x{grid[1]}"


def episode_cache_dir(ep: EpisodeRef, image_size, grid) -> Path:
    """The cache folder of one episode: under the dataset that holds its files
    (``harness.core.dataformat.episode_home``)."""
    return cache_root(episode_home(ep.folder), image_size, grid) / ep.name


def _cache_key(ep: EpisodeRef, image_size, grid, noisy: bool = True) -> dict:
    digest = hashlib.sha256((ep.folder / FRAMES_TABLE).read_bytes()).hexdigest()
    return {
        "cache_version": CACHE_VERSION,
        "episode": ep.name,
        "frames": ep.frames,
        "frames_csv_sha256": digest,
        "image_size": list(image_size),
        "grid": list(grid),
        "max_depth_m": ep.max_depth_m,
        "noise_config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(NoiseConfig()).items()},
        "noisy": bool(noisy),
    }


def _cache_valid(folder: Path, key: dict) -> bool:
    """A cache folder serves ``key`` when it was built from the same inputs, and holds the f(M)
    arrays if the key asks for them (a cache with them also serves a clean-only request)."""
    p = folder / "cache.json"
    files = CACHE_FILES if key.get("noisy", True) else CLEAN_FILES
    if not p.is_file() or not all((folder / f"{n}.npy").is_file() for n in files):
        return False
    stored = json.loads(p.read_text())
    has_noisy = stored.pop("noisy", True)  # caches written before the flag hold every array
    wanted = json.loads(json.dumps(key))
    wants_noisy = wanted.pop("noisy", True)
    return stored == wanted and (has_noisy or not wants_noisy)


def build_episode_cache(ep: EpisodeRef, image_size, grid, on_frame=None, noisy: bool = True) -> Path:
    """Build (or keep, if valid) one episode's cache folder (:func:`episode_cache_dir`); returns it.
    ``noisy``: also the f(M) arrays (the slow part)."""
    final = episode_cache_dir(ep, image_size, grid)
    root = final.parent
    key = _cache_key(ep, image_size, grid, noisy)
    if _cache_valid(final, key):
        return final
    root.mkdir(parents=True, exist_ok=True)
    _remove_dead_builds(root, ep.name)
    tmp = root / f".tmp-{ep.name}-{os.getpid()}"  # one per process: DDP ranks may build at once
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir()
    try:
        _fill_cache(ep, tmp, image_size, grid, noisy, on_frame, key)
    except BaseException:  # a damaged frame (or a kill) leaves no temporary folder behind
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if final.exists() and not _cache_valid(final, key):
        shutil.rmtree(final, ignore_errors=True)  # stale
    try:
        os.replace(tmp, final)
    except OSError:
        if not _cache_valid(final, key):  # not another process's finished build: a real error
            raise
        shutil.rmtree(tmp, ignore_errors=True)
    return final


def _fill_cache(ep, tmp: Path, image_size, grid, noisy: bool, on_frame, key: dict) -> None:
    h, w = image_size
    k, n = len(CAMERAS), len(CAMERAS) * grid[0] * grid[1]
    shapes = {
        "images": ((ep.frames, k, h, w, 3), np.uint8),
        "target": ((ep.frames, n), np.float32),
        "noisy_target": ((ep.frames, n), np.float32),
        "masks": ((ep.frames, k, h, w), np.uint8),
        "noisy_masks": ((ep.frames, k, h, w), np.uint8),
    }
    if not noisy:
        shapes = {name: v for name, v in shapes.items() if name in CLEAN_FILES}
    arrays = {
        name: np.lib.format.open_memmap(tmp / f"{name}.npy", mode="w+", dtype=dt, shape=shape)
        for name, (shape, dt) in shapes.items()
    }
    for f in range(ep.frames):
        sample = frame_arrays(ep, f, image_size, grid, noisy)
        for name, arr in arrays.items():
            arr[f] = sample[name]
        if on_frame is not None:
            on_frame(1)
    for arr in arrays.values():
        arr.flush()
    del arrays
    (tmp / "cache.json").write_text(json.dumps(key, indent=1, sort_keys=True) + "\n")


def _remove_dead_builds(root: Path, name: str) -> None:
    """Remove temporary build folders of ``name`` left by processes that no longer run."""
    for p in root.glob(f".tmp-{name}-*"):
        pid = p.name.rsplit("-", 1)[-1]
        if not pid.isdigit():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            shutil.rmtree(p, ignore_errors=True)
        except PermissionError:
            pass


def _build_one(args) -> str:
    ep, image_size, grid, noisy = args
    return str(build_episode_cache(ep, image_size, grid, noisy=noisy))


def build_cache(episodes: list[EpisodeRef], image_size: tuple[int, int], grid: tuple[int, int],
                progress: bool = True, workers: int = 1, noisy: bool = True) -> list[Path]:  # fmt: skip
    """Build the caches of ``episodes`` that are missing or stale, each in its
    :func:`episode_cache_dir`; ``workers`` > 1 builds episodes in spawned processes. Returns the
    episodes' cache folders, in order."""
    import sys

    from tqdm import tqdm

    folders = [episode_cache_dir(e, image_size, grid) for e in episodes]
    todo = [e for e, f in zip(episodes, folders, strict=True)
            if not _cache_valid(f, _cache_key(e, image_size, grid, noisy))]  # fmt: skip
    if not todo:
        return folders
    bar = tqdm(total=sum(e.frames for e in todo), unit="frame", desc=f"cache {folders[0].parent.name}",
               file=sys.stderr, disable=not progress, dynamic_ncols=True)  # fmt: skip
    try:
        if workers <= 1:
            for e in todo:
                build_episode_cache(e, image_size, grid, on_frame=bar.update, noisy=noisy)
        else:
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor

            with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as pool:
                jobs = [(e, tuple(image_size), tuple(grid), noisy) for e in todo]
                for e, _ in zip(todo, pool.map(_build_one, jobs), strict=True):
                    bar.update(e.frames)
    finally:
        bar.close()
    return folders


# ------------------------------------------------------------------ the dataset


_MEAN = np.array(IMAGENET_MEAN, np.float32).reshape(1, 3, 1, 1)
_INV_STD = (1.0 / np.array(IMAGENET_STD, np.float32)).reshape(1, 3, 1, 1)


def normalise_images_np(rgb_u8: np.ndarray) -> np.ndarray:
    """(K, H, W, 3) uint8 -> (K, 3, H, W) float32 ImageNet-normalised: ``model.cilpp.normalise_images``
    for one sample, in numpy (within 1e-6 of it). Per-sample torch ops run on torch's intra-op
    threads, which on 2 busy cores cost ~45 ms per call instead of ~0.5 ms."""
    x = np.asarray(rgb_u8).transpose(0, 3, 1, 2).astype(np.float32) / np.float32(255.0)  # (K, 3, H, W)
    return (x - _MEAN) * _INV_STD


STANDSTILL_MPS = 0.5  # [m/s] below this the ego counts as standing (``standstill_keep``)


#: Speed bin edges of ``balance_bin`` [m/s]: standing, crawling, town speed, faster.
BALANCE_SPEED_EDGES_MPS = (0.5, 3.0, 6.0)
N_BALANCE_BINS = 2 * (len(BALANCE_SPEED_EDGES_MPS) + 1)


def balance_bin(speed_mps: np.ndarray, acceleration: np.ndarray) -> np.ndarray:
    """Bin index of each frame: speed bin (``BALANCE_SPEED_EDGES_MPS``) x (accelerating or not)."""
    s = np.searchsorted(np.asarray(BALANCE_SPEED_EDGES_MPS), np.asarray(speed_mps), side="right")
    return (2 * s + (np.asarray(acceleration) > 0.0)).astype(np.int64)


def _read_frames_table(path: Path, cols: list[str]) -> pd.DataFrame:
    """``cols`` of an episode's frames table, every value a finite number, or a one-line
    ``SumodriveError`` naming the file, the row and the column (a NaN label would train silently)."""
    fix = "re-collect that episode (delete its folder and run the same collect again)"
    try:
        t = pd.read_csv(path, usecols=cols)
    except (OSError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise SumodriveError(f"{path} cannot be read ({reason}); {fix}") from None
    for c in cols:
        values = pd.to_numeric(t[c], errors="coerce").to_numpy(np.float64)
        bad = np.nonzero(~np.isfinite(values))[0]
        if len(bad):
            v = t[c].iloc[bad[0]]
            shown = repr(v) if isinstance(v, str) else str(float(v))  # nan also for an empty field
            raise SumodriveError(f"{path}: line {int(bad[0]) + 2} has {shown} in column {c}, not a "
                                 f"finite number ({len(bad)} such line(s)); {fix}")  # fmt: skip
        t[c] = values
    return t


class DrivingDataset(Dataset):
    """Samples of the given episodes (see the module docstring for the sample's fields).

    Args:
        data_dir: the collection folder (``DATA``).
        episodes: which episodes (``list_episodes`` / ``select_episodes`` / ``split_episodes``);
            None = all.
        image_size: (H, W) of the network's images; grid: (h, w) tokens per camera
            (``model.presets``: ``preset.image_size``, ``preset.token_grid``).
        n_commands: 4 or 6.
        noisy: the target (and masks) from f(M) instead of M.
        with_masks: also return the full-resolution masks.
        frame_stride: use every n-th frame of each episode; :meth:`set_epoch` moves the offset so
            that successive epochs see different frames.
        standstill_keep: keep this fraction of the frames in which the expert stands and keeps
            braking (speed < ``STANDSTILL_MPS``, acceleration <= 0), drawn afresh for every epoch
            from a generator seeded by (``seed``, epoch); frames in which it starts off are kept.
        seed: seeds the standstill draw.
        balance_bins: each epoch draws ``len`` frames (with replacement, from a generator seeded by
            (``seed``, epoch)) so that every (speed, acceleration-sign) bin (``balance_bin``) holds
            the same expected share, after the stride and the standstill thinning.
        source: "cache" (build if needed, then memory-map) or "png" (decode per sample; slow).
        progress: show the cache build's progress bar.
        cache_workers: processes that build the cache.
        augment: a ``model.augment.PhotometricAugment`` applied to the uint8 images of every sample
            (seeded per epoch, episode, frame and camera); None for validation.
        with_labels: also return the renderer's segmentation and depth of each camera at the
            token grid's 4x resolution (``seg`` (K, 4h, 4w) int64 class ids of
            ``model.dense.SEG_CLASSES``, ``depth`` (K, 4h, 4w) float32 log-metres), from a
            label cache built once like the image cache (``model.dense``).
    """

    def __init__(
        self,
        data_dir: str | os.PathLike,
        episodes: list[EpisodeRef] | None = None,
        image_size: tuple[int, int] = (96, 96),
        grid: tuple[int, int] = (6, 6),
        n_commands: int = 4,
        noisy: bool = False,
        with_masks: bool = False,
        frame_stride: int = 1,
        standstill_keep: float = 1.0,
        seed: int = 0,
        source: str = "cache",
        progress: bool = True,
        cache_workers: int = 1,
        balance_bins: bool = False,
        augment=None,
        with_labels: bool = False,
    ):
        if source not in ("cache", "png"):
            raise SumodriveError(f"source must be 'cache' or 'png', got {source!r}")
        if n_commands not in (4, 6):
            raise SumodriveError(f"n_commands must be 4 or 6, got {n_commands}")
        if frame_stride < 1:
            raise SumodriveError(f"frame_stride must be >= 1, got {frame_stride}")
        if not 0 < standstill_keep <= 1:
            raise SumodriveError(f"standstill_keep must be in (0, 1], got {standstill_keep}")
        self.data_dir = Path(data_dir)
        self.episodes = list(episodes) if episodes is not None else list_episodes(data_dir)
        if not self.episodes:
            raise SumodriveError(f"{data_dir} holds no complete episode; run `sumodrive collect` first")
        self.image_size = (int(image_size[0]), int(image_size[1]))
        self.grid = (int(grid[0]), int(grid[1]))
        self.n_commands = n_commands
        self.noisy = noisy
        self.with_masks = with_masks
        self.frame_stride = frame_stride
        self.standstill_keep = float(standstill_keep)
        self.seed = int(seed)
        self.balance_bins = bool(balance_bins)
        self.source = source
        self.augment = augment
        self.with_labels = bool(with_labels)
        self._load_measurements()
        if source == "cache":
            self.cache_dirs = build_cache(self.episodes, self.image_size, self.grid, progress, cache_workers,
                                          noisy=noisy)  # fmt: skip
        if self.with_labels:
            from sumodrive.model.dense import build_label_cache

            self.label_dirs = build_label_cache(self.episodes, self.label_size, progress)
        self._maps: dict[int, dict[str, NpyRows]] = {}
        self._label_maps: dict[int, dict[str, NpyRows]] = {}
        self.set_epoch(0)

    @property
    def label_size(self) -> tuple[int, int]:
        """(H, W) of the segmentation and depth labels: 4x the token grid (stride 4 at the cpu preset)."""
        return 4 * self.grid[0], 4 * self.grid[1]

    def _load_measurements(self) -> None:
        cols = ["frame", "speed_mps", "command", "steer", "acceleration", "noise"]
        tables = []
        for i, ep in enumerate(self.episodes):
            t = _read_frames_table(ep.folder / FRAMES_TABLE, cols)
            if len(t) != ep.frames or not np.array_equal(t["frame"].to_numpy(), np.arange(ep.frames)):
                raise SumodriveError(
                    f"{ep.folder}/{FRAMES_TABLE} does not hold frames 0..{ep.frames - 1}; re-collect it"
                )
            t["episode"] = i
            tables.append(t)
        t = pd.concat(tables, ignore_index=True)
        bad = sorted(set(t["command"][(t["command"] < 1) | (t["command"] > self.n_commands)].tolist()))
        if bad:
            raise SumodriveError(
                f"the episodes hold command codes {bad}, outside 1..{self.n_commands}; "
                f"use n_commands=6 for towns with lane changes"
            )
        self._episode = t["episode"].to_numpy(np.int64)
        self._frame = t["frame"].to_numpy(np.int64)
        self._speed = t["speed_mps"].to_numpy(np.float32)
        self._command = t["command"].to_numpy(np.int64)
        self._action = t[["steer", "acceleration"]].to_numpy(np.float32)
        self._noise = t["noise"].to_numpy(np.int64)

    def set_epoch(self, epoch: int) -> None:
        """Select the frames of ``epoch``: those with ``frame % stride == epoch % stride``, less the
        standstill frames not drawn for this epoch (``standstill_keep``)."""
        self._epoch = int(epoch)
        offset = int(epoch) % self.frame_stride
        rows = np.nonzero(self._frame % self.frame_stride == offset)[0]
        if self.standstill_keep < 1.0:
            waiting = (self._speed[rows] < STANDSTILL_MPS) & (self._action[rows, 1] <= 0.0)
            draw = np.random.default_rng([self.seed, int(epoch)]).random(len(rows))
            rows = rows[~waiting | (draw < self.standstill_keep)]
        if self.balance_bins and len(rows):
            bins = balance_bin(self._speed[rows], self._action[rows, 1])
            counts = np.bincount(bins, minlength=N_BALANCE_BINS)
            p = 1.0 / counts[bins]
            rng = np.random.default_rng([self.seed, int(epoch), 1])
            rows = np.sort(rows[rng.choice(len(rows), size=len(rows), replace=True, p=p / p.sum())])
        self._rows = rows

    def __len__(self) -> int:
        return len(self._rows)

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_maps"] = {}  # each process reads its own headers
        state["_label_maps"] = {}
        return state

    def _map(self, episode: int) -> dict[str, NpyRows]:
        m = self._maps.get(episode)
        if m is None:
            folder = self.cache_dirs[episode]
            m = {n: NpyRows(folder / f"{n}.npy") for n in (CACHE_FILES if self.noisy else CLEAN_FILES)}
            self._maps[episode] = m
        return m

    def arrays(self, index: int) -> dict:
        """The raw arrays of sample ``index`` (uint8 images and masks, float32 targets)."""
        row = int(self._rows[index])
        e, f = int(self._episode[row]), int(self._frame[row])
        if self.source == "png":
            return frame_arrays(self.episodes[e], f, self.image_size, self.grid, self.noisy)
        m = self._map(e)
        names = ("images", "noisy_target" if self.noisy else "target")
        if self.with_masks:
            names += ("noisy_masks" if self.noisy else "masks",)
        return {n: m[n][f] for n in names}

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        if not 0 <= index < len(self):
            raise IndexError(f"sample {index} of {len(self)}")
        row = int(self._rows[index])
        a = self.arrays(index)
        images = a["images"]
        if self.augment is not None:
            ep_name = self.episodes[int(self._episode[row])].name
            images = self.augment(images, self._epoch, ep_name, int(self._frame[row]))
        sample = {
            "images": torch.from_numpy(normalise_images_np(images)),
            "speed": normalise_speed(torch.tensor(self._speed[row])),
            "command": torch.from_numpy(np.eye(self.n_commands, dtype=np.float32)[self._command[row] - 1]),
            "action": torch.from_numpy(self._action[row].copy()),
            "target": torch.from_numpy(np.array(a["noisy_target" if self.noisy else "target"], dtype=np.float32)),
            "noise": torch.tensor(self._noise[row]),
            "episode": torch.tensor(self._episode[row]),
            "frame": torch.tensor(self._frame[row]),
        }
        if self.with_masks:
            m = a["noisy_masks" if self.noisy else "masks"]
            sample["masks"] = torch.from_numpy(np.asarray(m, dtype=np.float32) / np.float32(255.0))
        if self.with_labels:
            e, f = int(self._episode[row]), int(self._frame[row])
            lm = self._label_maps.get(e)
            if lm is None:
                folder = self.label_dirs[e]
                lm = {n: NpyRows(folder / f"{n}.npy") for n in ("seg", "depth")}
                self._label_maps[e] = lm
            sample["seg"] = torch.from_numpy(np.asarray(lm["seg"][f], dtype=np.int64))
            sample["depth"] = torch.from_numpy(np.asarray(lm["depth"][f], dtype=np.float32))
        return sample
