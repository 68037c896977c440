"""`cpgexp train --video` for the biped: its final evaluation episode as a side-view stick figure.

The analytic model has no camera, so frames are drawn (matplotlib, off-screen) from the
episode's recorded control ticks, with the stance foot where the episode put it, so the
video shows the robot travel; cpgexp.video's writer encodes them (MP4 or GIF).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cpgexp.biped3.analytic import points
from cpgexp.biped3.world import biped_params
from cpgexp.schema import Biped3Config
from cpgexp.video import open_writer

FPS = 30.0  # about; exactly control_hz / round(control_hz / FPS)
SIZE_IN = (6.4, 3.2)  # inches at 100 dpi: 640 x 320 pixels
LIMBS = (("stance_foot", "hip", "C0"), ("hip", "swing_foot", "C1"), ("hip", "torso", "k"))


def write_biped_video(path: Path, ticks: list[list[float]], robot: Biped3Config,
                      title: str) -> int:
    """Encode about one frame per 1/FPS s of `ticks` (rows t_s, step, stance_foot_x, θ1..θ3, …);
    returns the number of frames."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    params = biped_params(robot)
    every = max(1, round(robot.control_hz / FPS))  # every `every`-th tick, so real time
    fig, ax = plt.subplots(figsize=SIZE_IN, dpi=100)
    writer = open_writer(Path(path), robot.control_hz / every)
    frames = 0
    try:
        for row in ticks[::every]:
            t, step, foot_x = row[0], int(row[1]), row[2]
            pts = points(params, np.asarray(row[3:6]), foot=np.array([foot_x, 0.0]))
            ax.clear()
            ax.axhline(0.0, color="grey", lw=0.8)
            for a, b, color in LIMBS:
                ax.plot([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]], color=color, lw=2.5)
            hip_x = pts["hip"][0]
            ax.set_xlim(hip_x - 1.5, hip_x + 1.5)
            ax.set_ylim(-0.1, 1.6)
            ax.set_aspect("equal")
            ax.set_title(f"{title}   t {t:5.2f} s   step {step}", fontsize=9)
            fig.canvas.draw()
            writer.append_data(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
            frames += 1
    finally:
        writer.close()
        plt.close(fig)
    return frames
