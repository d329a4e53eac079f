"""The tank axes and the rotation inputs of the FMU (docs/formulation.md eq. 82), drawn for the
x-z plane of a 2D slice: the tank at rest and pitched by theta about the pivot
tank.reference_point, gravity in world and in tank axes, and the sign of each input.

    .venv/bin/python examples/rotation_axes.py --out docs/figures/rotation_axes.png
"""

import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rotate(points, theta, pivot):
    """Tank axes to world axes: R = Ry(theta) in the x-z plane, which lowers the +x end."""
    c, s = math.cos(theta), math.sin(theta)
    px, pz = pivot
    return [(px + c * (x - px) + s * (z - pz), pz - s * (x - px) + c * (z - pz)) for x, z in points]


def draw_tank(ax, theta, pivot, length, height, depth, style, surface):
    outline = rotate([(0, height), (0, 0), (length, 0), (length, height)], theta, pivot)
    ax.plot(*zip(*outline), **style)
    # the liquid, level in the world: its surface at the still depth through the tank's centre
    centre = rotate([(0.5 * length, depth)], theta, pivot)[0]
    half = 0.5 * length / math.cos(theta)
    ax.plot([centre[0] - half, centre[0] + half], [centre[1], centre[1]], color=surface, lw=1.5)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/figures/rotation_axes.png")
    args = parser.parse_args()
    length, height, depth, theta = 1.0, 0.6, 0.3, math.radians(15.0)
    pivot = (0.5 * length, 0.0)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    draw_tank(ax, 0.0, pivot, length, height, depth, {"color": "0.7", "ls": "--", "lw": 1}, "0.7")
    draw_tank(ax, theta, pivot, length, height, depth, {"color": "k", "lw": 2}, "tab:blue")
    # tank axes at the inner corner x = 0, z = 0
    origin = rotate([(0.0, 0.0)], theta, pivot)[0]
    for (dx, dz), name in [((0.25, 0.0), "x (tank)"), ((0.0, 0.25), "z (tank)")]:
        tip = rotate([(dx, dz)], theta, pivot)[0]
        ax.annotate("", xy=tip, xytext=origin, arrowprops={"arrowstyle": "->", "color": "tab:red", "lw": 1.5})
        ax.text(tip[0], tip[1] + 0.02, name, color="tab:red")
    ax.plot(*pivot, "ko")
    ax.text(pivot[0] + 0.02, pivot[1] - 0.07, "pivot: tank.reference_point", fontsize=9)
    # the pitch, positive about y (into the page for a right-handed x-z-y): lowers the +x end
    ax.annotate(
        "",
        xy=rotate([(length, 0.25)], theta, pivot)[0],
        xytext=(length, 0.25),
        arrowprops={"arrowstyle": "->", "color": "tab:green", "connectionstyle": "arc3,rad=-0.3"},
    )
    ax.text(1.05 * length, -0.02, "tank.angle.y = theta > 0\n(+x end down)", color="tab:green", fontsize=9)
    ax.annotate("", xy=(1.2, 0.15), xytext=(1.2, 0.45), arrowprops={"arrowstyle": "->", "lw": 1.5})
    ax.text(1.23, 0.3, "g (world)\ng (sin theta, 0, -cos theta)\nin tank axes", fontsize=9)
    ax.text(-0.38, -0.12, "inputs in tank axes:\ntank.acceleration.* (the pivot's)\n"
            "tank.angular_velocity.*, tank.angular_acceleration.*\n"
            "tank to world R = Rz(angle.z) Ry(angle.y) Rx(angle.x)", fontsize=8, va="top")
    ax.set_aspect("equal")
    ax.set_xlim(-0.4, 1.9)
    ax.set_ylim(-0.45, 0.75)
    ax.axis("off")
    ax.set_title("Tank axes, pivot and pitch (docs/formulation.md eq. 82); 2D slice, y into the page")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
