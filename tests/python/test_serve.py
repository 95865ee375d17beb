"""`duorender serve` (serve/server.h) from outside, as a user meets it: the page
in headless Chromium (Debian's chromium-driver and python3-selenium), its
numbers against the CLI's, and the server's refusals and shutdown.
"""
import http.client
import json
import os
import pathlib
import signal
import subprocess
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"
CLI = os.environ.get("DUORENDER_CLI", str(ROOT / "build" / "app" / "duorender"))


class Server:
    def __init__(self, *args, cwd=None):
        self.process = subprocess.Popen([CLI, "serve", *map(str, args), "--port", "0"], stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True, cwd=cwd)
        line = self.process.stdout.readline()
        assert "http://127.0.0.1:" in line, line + self.process.stderr.read()
        self.port = int(line.split("http://127.0.0.1:")[1].split("/")[0])

    def request(self, method, path, body=None):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        c.request(method, path, body=body, headers={"Content-Type": "application/json"} if body else {})
        r = c.getresponse()
        return r.status, r.read()

    def stop(self, sig=signal.SIGINT):
        self.process.send_signal(sig)
        out, _ = self.process.communicate(timeout=20)
        return self.process.returncode, out


@pytest.fixture
def server(tmp_path):
    s = Server(SCENES, cwd=tmp_path)
    yield s
    if s.process.poll() is None:
        s.stop()


def test_requests_outside_the_folder_and_oversized_ones_are_refused(server, tmp_path):
    assert server.request("GET", "/files/acne-grazing.json")[0] == 200
    for path in ["/files/../CMakeLists.txt", "/files/..%2FCMakeLists.txt", "/files/%2Fetc%2Fpasswd",
                 "/files//etc/passwd", "/files/textures", "/files/missing.json"]:
        assert server.request("GET", path)[0] == 404, path
    status, _ = server.request("POST", "/api/view", body=b"x" * (65 * 1024))
    assert status == 413, "a body over 64 KiB"
    status, body = server.request("POST", "/api/view", body=json.dumps({"scene": "../README.md"}))
    assert status == 400 and b"not a scene of this explorer" in body
    status, body = server.request("POST", "/api/view", body=json.dumps(
        {"scene": "acne-grazing.json", "set": {"shadow.resolution": -1}}))
    assert status == 400 and b"shadow.resolution" in body, "the CLI's words for a bad setting"


def test_save_writes_the_last_view_where_the_explorer_started(server, tmp_path):
    assert server.request("POST", "/api/save")[0] == 400, "no view yet"
    status, _ = server.request("POST", "/api/view", body=json.dumps(
        {"scene": "acne-grazing.json", "set": {"camera.width": 64, "camera.height": 48}}))
    assert status == 200
    status, body = server.request("POST", "/api/save")
    assert status == 200
    folder = pathlib.Path(json.loads(body)["folder"])
    assert folder.parent == tmp_path / "explorer-saves"
    assert {p.name for p in folder.iterdir()} == {"raster.exr", "reference.exr", "compare.json"}
    assert "shadow" in json.loads((folder / "compare.json").read_text())
    assert not (SCENES / "explorer-saves").exists(), "nothing is written into the served folder"


def test_a_newer_view_cancels_the_one_in_flight(server):
    import threading
    big = {"scene": "acne-grazing.json", "set": {"camera.width": 4096, "camera.height": 4096}}
    small = {"scene": "acne-grazing.json", "set": {"camera.width": 64, "camera.height": 48}}
    first = {}
    slow = threading.Thread(target=lambda: first.update(status=server.request("POST", "/api/view", json.dumps(big))[0]))
    started = time.monotonic()
    slow.start()
    time.sleep(0.3)
    status, body = server.request("POST", "/api/view", json.dumps(small))
    slow.join()
    # Measured when written: the 4096² view alone takes 15.2 s here; cancelled, both answered in 0.72 s.
    assert status == 200 and "numbers" in json.loads(body)
    assert first["status"] == 409, "the older view gave way"
    print(f"both answered {time.monotonic() - started:.2f} s after the first was sent")


def test_a_link_out_of_the_folder_is_not_followed(tmp_path):
    (tmp_path / "scene.json").write_text((SCENES / "acne-grazing.json").read_text())
    (tmp_path / "outside").symlink_to(ROOT / "CMakeLists.txt")
    s = Server(tmp_path)
    try:
        assert s.request("GET", "/files/scene.json")[0] == 200
        assert s.request("GET", "/files/outside")[0] == 404
    finally:
        s.stop()


def test_a_non_loopback_bind_needs_its_flag():
    done = subprocess.run([CLI, "serve", SCENES, "--bind", "0.0.0.0", "--port", "0"], capture_output=True, text=True,
                          timeout=20)
    assert done.returncode == 2 and "--allow-remote" in done.stderr, done.stderr


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_the_server_ends_cleanly_on_a_signal(sig):
    s = Server(SCENES)
    assert s.request("GET", "/api/scenes")[0] == 200
    code, out = s.stop(sig)
    assert code == 0 and "stopped" in out


def acne_rate_by_cli(tmp_path, sets):
    scene = SCENES / "acne-grazing.json"
    for backend in ("raster", "raytrace"):
        # The reference takes the scene values only; shadow.* are the raster's.
        args = [a for k, v in sets.items() if backend == "raster" or not k.startswith("shadow.")
                for a in ("--set", f"{k}={v}")]
        done = subprocess.run([CLI, "render", scene, "-b", backend, *args, "-o", tmp_path / f"{backend}.exr"],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    done = subprocess.run([CLI, "compare", tmp_path / "raytrace.exr", tmp_path / "raster.exr", "--json",
                           tmp_path / "c.json"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads((tmp_path / "c.json").read_text())["shadow"]["sun"]["acne_rate"]


def test_the_page_shows_the_clis_acne_rate_as_the_light_moves(server, tmp_path):
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
    if not pathlib.Path("/usr/bin/chromedriver").exists():
        pytest.skip("no chromedriver (scripts/install-deps installs chromium-driver)")
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.get(f"http://127.0.0.1:{server.port}/")
        wait = WebDriverWait(driver, 60, poll_frequency=0.02)
        # The page times each view from the change event to the new image ("ready in N ms").
        latency = lambda: driver.find_element(By.ID, "status").text
        views = lambda: int(driver.find_element(By.TAG_NAME, "body").get_attribute("data-views") or 0)
        wait.until(lambda d: views() >= 1)
        driver.execute_script("document.getElementById('scene').value = 'acne-grazing.json';"
                              "document.getElementById('scene').dispatchEvent(new Event('change'));")
        wait.until(lambda d: views() >= 2)

        def release(control, value, what):
            # A control set and released as a user does (input, then change), and the new image awaited.
            before, released = views(), time.monotonic()
            driver.execute_script(f"const s = document.getElementById('set-{control}'); s.value = {json.dumps(value)};"
                                  "s.dispatchEvent(new Event('input')); s.dispatchEvent(new Event('change'));")
            wait.until(lambda d: views() > before and d.find_element(By.ID, "status").get_attribute("data-state") == "ready")
            print(f"slider release to new image, {what}: {latency()} "
                  f"({1000 * (time.monotonic() - released):.0f} ms by the test's clock)")
            return float(driver.find_element(By.ID, "acne-sun").get_attribute("data-value"))

        # The elevation slider released at 2°: the sun grazes the floor.
        shown = release("lights.sun.elevation_deg", 2, "a new reference")
        assert driver.find_element(By.ID, "raster-img").get_attribute("src").startswith("data:image/png;base64,")
        # The same view from the CLI, by the command the page offers.
        command = driver.find_element(By.ID, "command").get_attribute("value")
        assert "--set lights.sun.elevation_deg=2 " in command, command
        assert shown == acne_rate_by_cli(tmp_path, {"lights.sun.elevation_deg": 2})
        # A technique's setting: the reference is cached, the raster frame alone re-renders.
        unbiased = release("shadow.bias", "none", "the raster only")
        assert unbiased == acne_rate_by_cli(tmp_path, {"lights.sun.elevation_deg": 2, "shadow.bias": "none"})
        assert unbiased > 0.1 > shown, "no bias at 2° is acne; the default slope bias is not"
        driver.save_screenshot(str(tmp_path / "explorer.png"))
        errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]
        assert errors == [], errors
    finally:
        driver.quit()
