"""``sumodrive render``: its warm-up shows on stderr, and the frame does not depend on the bar."""

from __future__ import annotations

from sumodrive.harness.cli import main


def test_render_shows_its_warm_up_unless_no_progress_and_renders_the_same_frame(tmp_path, capsys):
    args = ["render", "--town", "town02", "--density", "regular", "--seed", "3", "--warmup", "12"]
    capsys.readouterr()
    assert main([*args, "--out", str(tmp_path / "a")]) == 0
    out, err = capsys.readouterr()
    assert out.startswith("wrote 16 files to ")
    bar = err.rsplit("\r", 1)[-1]  # the bar's last state
    assert bar.startswith("warm-up: 100%|") and "| 12/12 [" in bar and "step/s" in bar, err
    assert main([*args, "--out", str(tmp_path / "b"), "--no-progress"]) == 0
    assert capsys.readouterr().err == ""
    for name in ("rgb_central.png", "seg_left.png", "depth_right.npy", "sheet.png"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
