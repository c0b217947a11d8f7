"""Push demos as animations: pybullet's top view, frame by frame, with the goal drawn in.

:func:`write_gif` turns the pictures a push recorded (every :data:`GIF_EVERY`
frames) into an animated GIF at four times real time: the goal as a red ring
of the tolerance's radius, the playpen as a grey circle. Written atomically.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from playpen.atomic import write_atomic
from playpen.config import Config
from playpen.errors import BadInput

if TYPE_CHECKING:
    from agent.push import PushResult

__all__ = ["GIF_EVERY", "write_gif"]

GIF_EVERY = 5
"""Frames between the animation's pictures (0.5 s at 10 Hz)."""


def write_gif(path: Path, result: PushResult, config: Config) -> Path:
    """The push as an animated GIF (pybullet's top view): the goal drawn in as a red
    ring of the tolerance's radius, the playpen as a grey circle."""
    from PIL import Image, ImageDraw

    if not result.frames:
        raise BadInput(f"{path}: the push recorded no pictures to animate")
    height, width = result.frames[0].shape[:2]
    span = config.world.playpen_radius * 2.5  # render_top's field of view

    def pixel(x: float, y: float) -> tuple[float, float]:
        return ((x / span + 0.5) * width, (0.5 - y / span) * height)

    gx, gy = pixel(*result.goal)
    radius = config.plan.tolerance / span * width
    pen = config.world.playpen_radius / span * width
    cx, cy = pixel(0.0, 0.0)
    pictures = []
    for frame in result.frames:
        picture = Image.fromarray(frame)
        draw = ImageDraw.Draw(picture)
        draw.ellipse((cx - pen, cy - pen, cx + pen, cy + pen), outline=(90, 90, 90), width=1)
        draw.ellipse(
            (gx - radius, gy - radius, gx + radius, gy + radius), outline=(220, 30, 30), width=2
        )
        draw.line((gx - 4, gy, gx + 4, gy), fill=(220, 30, 30))
        draw.line((gx, gy - 4, gx, gy + 4), fill=(220, 30, 30))
        # the fast octree finds a picture's 256 colours in a third of the median cut's time
        pictures.append(picture.quantize(colors=256, method=Image.Quantize.FASTOCTREE))
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomic(
        path,
        lambda stream: pictures[0].save(
            stream,
            format="GIF",
            save_all=True,
            append_images=pictures[1:],
            duration=round(1000 * GIF_EVERY / config.rate_hz / 4),  # 4x real time
            loop=0,
        ),
    )
