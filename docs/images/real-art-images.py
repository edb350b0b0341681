#!/usr/bin/env python3
"""Makes docs/images/real-art-{stroke,parts,sprite}.png (docs/authoring.md): three real files of the
public-domain openclipart-svg package, each as three panels: the picture as rsvg-convert renders it,
the hull and mesh `meko import` + `meko bake --preview` make of it (default options, the rubber
preset), and the body after a 2 s drop onto a floor in `meko simulate --frames`. The sprite is an
openclipart drawing rendered to a 256-pixel PNG first, then imported as an image.

    scripts/install-deps --with art
    python3 docs/images/real-art-images.py [MEKO]      (default: build/release/bin/meko)

Needs rsvg-convert and python3-matplotlib (for the side-by-side panels).
"""

import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

ROOT = "/usr/share/openclipart/svg"
FILES = [
    ("stroke", "shapes/arrows/arrow08_3.svg", "clip art drawn with a stroke (fill: none)"),
    ("parts", "animals/bugs/butterfly_jonvdveen_01.svg", "a drawing of 26 overlapping paths"),
    ("sprite", "animals/mammals/dogs/bored_dog_01.svg", "a sprite: the drawing as a 256-pixel PNG"),
]


def run(*command):
    subprocess.run(command, check=True, capture_output=True, text=True)


def drop_scene(asset, folder):
    """A floor 5 cm under the body, 3 body widths wide, and the body at rest above it."""
    with open(asset) as f:
        particles = json.load(f)["particles"]
    points = [p["position"] if isinstance(p, dict) else p for p in particles]
    low = min(y for _, y in points)
    half = max(abs(x) for x, _ in points) * 1.6
    scene = {"format": "meko-scene", "version": 1, "gravity": [0.0, -9.81], "integrator": "symplectic-euler",
             "stepping": "fixed", "dt": 1.0 / 120.0, "substeps": "auto",
             "contact": {"restitution": 0.0, "friction": 0.5},
             "obstacles": [[[-half, 0.0], [half, 0.0]]],
             "bodies": [{"asset": os.path.basename(asset), "position": [0.0, 0.05 - low], "velocity": [0.0, 0.0]}]}
    path = os.path.join(folder, "drop.scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def panels(meko, name, relative, caption, work, out):
    folder = os.path.join(work, name)
    os.makedirs(folder)
    picture = os.path.join(folder, "picture.png")
    source = os.path.join(ROOT, relative)
    if name == "sprite":
        run("rsvg-convert", "-w", "256", "-o", picture, source)
        source = picture
    else:
        run("rsvg-convert", "-w", "400", "-o", picture, source)
    hull = os.path.join(folder, name + ".hull.json")
    run(meko, "import", source, "-o", hull)
    with open(hull) as f:
        hull_name = json.load(f)["name"]
    run(meko, "bake", hull, "--format", "json", "--preview", "-o", folder)
    asset = os.path.join(folder, hull_name + ".greedy.meko.json")
    scene = drop_scene(asset, folder)
    run(meko, "simulate", scene, "--steps", "240", "--out", os.path.join(folder, "state.json"),
        "--frames", os.path.join(folder, "frames"), "--frame-every", "240", "--size", "480x360")
    images = [picture, os.path.join(folder, hull_name + ".greedy.png"),
              os.path.join(folder, "frames", "frame_000240.png")]
    titles = ["the picture", "meko import + bake (greedy)", "after 2 s on a floor (rubber)"]
    figure, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for axis, image, title in zip(axes, images, titles):
        axis.imshow(mpimg.imread(image))
        axis.set_title(title, fontsize=10)
        axis.axis("off")
    figure.suptitle("%s (%s)" % (relative, caption), fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=80)
    plt.close(figure)


def main():
    meko = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/release/bin/meko")
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as work:
        for name, relative, caption in FILES:
            out = os.path.join(here, "real-art-%s.png" % name)
            panels(meko, name, relative, caption, work, out)
            print("wrote", out)


if __name__ == "__main__":
    main()
