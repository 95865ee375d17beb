"""Shadow acne against cost on acne-grazing: every shadow.bias method at three
shadow.resolution values, the rasterizer's continuous acne measure (lit_deficit:
the mean light a fully lit surface loses to false shadow, compare.json) against
its shadow pass's time, one line per bias. Writes bias_sweep.png.

    PYTHONPATH=build/python python3 examples/bias_sweep.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import duorender

scene = duorender.load_scene("scenes/acne-grazing.json", set={"camera.width": 480, "camera.height": 320})
reference = duorender.render(scene, backend="raytrace")
for bias in ["none", "constant", "slope", "normal_offset", "slope+normal_offset", "receiver_plane"]:
    points = []
    for resolution in [256, 1024, 4096]:
        settings = {"shadow.bias": bias, "shadow.resolution": resolution}
        duorender.render(scene, settings=settings)  # warm: shader variants compile on first use
        test = duorender.render(scene, settings=settings)
        acne = duorender.compare(reference, test, metrics=["shadow"])["shadow"]["sun"]["lit_deficit"]
        points.append((test.passes["shadow.sun"], acne))
    plt.plot(*zip(*points), marker="o", label=bias)
plt.xscale("log"), plt.yscale("symlog", linthresh=1e-4), plt.ylim(bottom=0)
plt.xlabel("shadow pass (ms)"), plt.ylabel("lit_deficit (acne)"), plt.title("acne-grazing: bias × map resolution")
plt.legend(), plt.grid(alpha=0.3)
plt.savefig(sys.argv[1] if len(sys.argv) > 1 else "bias_sweep.png", dpi=120, bbox_inches="tight")
