"""The Python module against the CLI it mirrors (python/module.cpp).

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH=build/python and
DUORENDER_CLI the built `duorender`: round trips bit-identical to the CLI's
EXR, the CLI's refusals raised as duorender.InputError, channels that view
the render's memory, repeated renders in one process without growth, and
Ctrl-C.
"""
import os
import pathlib
import re
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import duorender

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"
CLI = os.environ.get("DUORENDER_CLI", str(ROOT / "build" / "app" / "duorender"))
SMALL = {"camera.width": 64, "camera.height": 48}


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


@pytest.mark.parametrize("backend,extra", [("raster", []), ("raytrace", []), ("pathtrace", ["--spp", "2"])])
def test_a_render_is_bit_identical_to_the_clis(tmp_path, backend, extra):
    scene_file = SCENES / "acne-grazing.json"
    done = cli("render", scene_file, "-b", backend, "--width", 64, "--height", 48, *extra, "-o", tmp_path / "cli.exr")
    assert done.returncode == 0, done.stderr
    spp = 2 if extra else None
    result = duorender.render(duorender.load_scene(scene_file, set=SMALL), backend=backend, spp=spp)
    result.write(tmp_path / "py.exr")
    from_cli, from_py = duorender.read_image(tmp_path / "cli.exr"), duorender.read_image(tmp_path / "py.exr")
    assert from_cli.channels == from_py.channels
    assert sorted(from_py.channels) == sorted(result.channels), "EXR orders the channels its own way"
    for name in result.channels:
        assert np.array_equal(from_cli[name], from_py[name]), name
        assert np.array_equal(from_py[name], result[name]), name
    for key in ("backend", "scene", "camera", "lights", "objects"):
        assert from_py.metadata[key] == from_cli.metadata[key], key


def test_channels_are_views_of_the_render(tmp_path):
    result = duorender.render(duorender.load_scene(SCENES / "acne-grazing.json", set=SMALL))
    beauty = result["beauty"]
    assert beauty.shape == (48, 64, 3) and beauty.dtype == np.float32
    assert beauty.base is result, "no copy: the array's base is the Result"
    assert result["depth"].shape == (48, 64)
    assert result["normal"].shape == (48, 64, 3)
    assert np.shares_memory(beauty, result["R"])
    result["R"][0, 0] = 123.0
    assert beauty[0, 0, 0] == 123.0, "one memory, two views"
    del result
    assert beauty.base is not None and beauty[0, 0, 0] == 123.0, "the view keeps its Result alive"
    with pytest.raises(duorender.InputError, match="no channel 'bogus'"):
        duorender.render(duorender.load_scene(SCENES / "acne-grazing.json", set=SMALL))["bogus"]


def test_a_result_carries_its_passes_device_and_settings():
    scene = duorender.load_scene(SCENES / "acne-grazing.json", set=SMALL)
    result = duorender.render(scene, settings={"shadow.resolution": 512, "shadow.bias": "none"})
    assert "gbuffer" in result.passes and "shadow.sun" in result.passes
    assert all(ms >= 0 for ms in result.passes.values())
    assert result.settings == {"shadow.resolution": 512, "shadow.bias": "none"}
    assert result.device == result.metadata["device"] != ""
    assert "512" in result.metadata["raster.shadow"], result.metadata["raster.shadow"]
    assert result.total_ms >= sum(result.passes.values()) * 0.99


def test_compare_is_compare_json(tmp_path):
    scene = duorender.load_scene(SCENES / "acne-grazing.json", set=SMALL)
    reference = duorender.render(scene, backend="raytrace")
    test = duorender.render(scene, settings={"shadow.bias": "none"})
    reference.write(tmp_path / "ref.exr")
    test.write(tmp_path / "test.exr")
    ours = duorender.compare(reference, test)
    by_path = duorender.compare(tmp_path / "ref.exr", tmp_path / "test.exr")
    done = cli("compare", tmp_path / "ref.exr", tmp_path / "test.exr", "--json", tmp_path / "c.json")
    assert done.returncode == 0, done.stderr
    import json
    theirs = json.loads((tmp_path / "c.json").read_text())
    for c in (ours, by_path):
        assert c["beauty"] == theirs["beauty"]
        assert c["shadow"]["sun"]["acne_rate"] == theirs["shadow"]["sun"]["acne_rate"]
    assert ours["shadow"]["sun"]["acne_rate"] > 0.1, "an unbiased map at grazing light is acne"
    only = duorender.compare(reference, test, metrics=["flip"])
    assert "flip" in only["beauty"] and "shadow" not in only


def test_settings_and_scenes_list_what_the_cli_lists():
    import json
    done = cli("settings", "--backend", "raster", "--json")
    assert done.returncode == 0
    assert duorender.settings("raster") == json.loads(done.stdout)
    assert {s["backend"] for s in duorender.settings()} >= {"raster", "raytrace", "ao", "pathtrace"}
    names = [s["name"] for s in duorender.scenes()]
    assert "cornell-box" in names and "acne-grazing" in names
    assert all(s["purpose"] for s in duorender.scenes())


# --- Bad input: what the CLI refuses (exit 2), the module raises as InputError,
# naming the same file. --------------------------------------------------------

BAD_SCENES = {
    "malformed.json": '{"format": "duorender-scene", "version": 1,',
    "infinite.json": None,  # the Cornell box with a field of infinite value (1e999)
    "unknown-key.json": '{"format": "duorender-scene", "version": 1, "camera": {}, "spheres": []}',
    "wrong-format.json": '{"format": "something-else", "version": 1}',
}


def bad_scene_files(tmp_path):
    files = []
    for name, text in BAD_SCENES.items():
        if text is None:
            text = re.sub(r'"vfov_deg": [0-9.]+', '"vfov_deg": 1e999', (SCENES / "cornell-box.json").read_text(), count=1)
            assert "1e999" in text
        (tmp_path / name).write_text(text)
        files.append(tmp_path / name)
    files.append(tmp_path / "missing.json")
    regressions = ROOT / "tests" / "fuzz" / "regressions"
    files += sorted(p for p in regressions.iterdir() if p.suffix in (".gltf", ".obj"))
    return files


def test_every_scene_the_cli_refuses_raises_input_error(tmp_path):
    refused = 0
    for file in bad_scene_files(tmp_path):
        done = cli("render", file, "-b", "raytrace", "--width", 8, "--height", 8, "-o", tmp_path / "out.exr")
        if done.returncode == 2:
            refused += 1
            with pytest.raises(duorender.InputError) as e:
                duorender.render(duorender.load_scene(file), backend="raytrace")
            assert file.name in str(e.value), (file, str(e.value))
        else:
            assert done.returncode == 0, (file, done.stderr)
            duorender.load_scene(file)
        assert not (tmp_path / "out.exr").exists()
    assert refused >= len(BAD_SCENES) + 1, "every hand-made bad scene and the missing file are refused"


def test_bad_values_and_sizes_raise_input_error(tmp_path):
    cornell = SCENES / "cornell-box.json"
    for kind, call in [
        ("absurd resolution", lambda: duorender.load_scene(cornell, set={"camera.width": 10**6})),
        ("a NaN value", lambda: duorender.load_scene(cornell, set={"camera.vfov_deg": float("nan")})),
        ("a renderer setting as a scene value", lambda: duorender.load_scene(cornell, set={"shadow.bias": "none"})),
        ("an unknown setting", lambda: duorender.render(duorender.load_scene(cornell, set=SMALL), settings={"shadow.bais": 1})),
        ("a bad setting value", lambda: duorender.render(duorender.load_scene(cornell, set=SMALL), settings={"shadow.resolution": -4})),
        ("an unknown backend", lambda: duorender.render(duorender.load_scene(cornell, set=SMALL), backend="vulkan")),
        ("a frame past the last", lambda: duorender.load_scene(SCENES / "acne-sweep.json", frame=99)),
    ]:
        with pytest.raises(duorender.InputError):
            call()
    # Images: what `compare` refuses, unreadable or oversized files included.
    images = sorted((ROOT / "tests" / "fuzz" / "regressions").glob("image-*")) + [tmp_path / "missing.exr"]
    for image in images:
        done = cli("compare", image, image)
        assert done.returncode == 2, (image, done.stdout, done.stderr)
        with pytest.raises(duorender.InputError) as e:
            duorender.compare(image, image)
        assert image.name in str(e.value)
    good = duorender.render(duorender.load_scene(cornell, set=SMALL))
    with pytest.raises(duorender.InputError):
        good.write(tmp_path / "out.tiff")
    other = duorender.render(duorender.load_scene(cornell, set={"camera.width": 32, "camera.height": 32}))
    with pytest.raises(duorender.InputError):
        duorender.compare(good, other)


def rss_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def test_a_hundred_raster_renders_do_not_grow():
    # Measured when written: 0.0 to 0.4 MiB between the 10th and the 110th
    # render of one process (one EGL context, targets reused). Bound 8 MiB:
    # a leak of one 64 × 48 frame's targets (about 0.2 MiB) per render would
    # pass 20 MiB.
    scene = duorender.load_scene(SCENES / "cornell-box.json", set=SMALL)
    for _ in range(10):
        duorender.render(scene)
    before = rss_mib()
    for _ in range(100):
        result = duorender.render(scene)
        assert result["beauty"].shape == (48, 64, 3)
    grown = rss_mib() - before
    print(f"RSS grew {grown:.2f} MiB over 100 raster renders")
    assert grown < 8.0


def test_ctrl_c_cancels_a_render_and_raises_keyboard_interrupt(tmp_path):
    scene = duorender.load_scene(SCENES / "cornell-box.json", set={"camera.width": 256, "camera.height": 256})
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        duorender.render(scene, backend="pathtrace", spp=100000).write(tmp_path / "never.exr")
    stopped = time.monotonic() - start
    timer.cancel()
    # Measured when written: 0.505 s (cancellation is checked between batches of
    # camera samples). Bound 2 s: a render that ran on would take hours.
    assert stopped < 2.0, f"the render stopped {stopped:.2f} s after it began (interrupted at 0.5 s)"
    assert not (tmp_path / "never.exr").exists()
    again = duorender.render(duorender.load_scene(SCENES / "cornell-box.json", set=SMALL), backend="raytrace")
    assert again["beauty"].shape == (48, 64, 3), "the next render runs: the cancellation is cleared"
