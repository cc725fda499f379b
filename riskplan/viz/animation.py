"""An episode as an animation: the map is drawn once, each frame adds one instant (see ``frames.draw_step``).

GIF via imageio's pillow plugin always works; MP4 needs the optional ``imageio-ffmpeg`` package.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import imageio.v3 as iio
import matplotlib.pyplot as plt
import numpy as np

from riskplan.errors import UserError
from riskplan.viz.frames import episode_title, draw_map, draw_step, episode_view, key_frame_strip, panel_size
from riskplan.viz.style import in_default_style

if TYPE_CHECKING:  # the records and options come in as data; viz needs no experiments code
    from riskplan.experiments.config import RenderConfig
    from riskplan.experiments.records import EpisodeRecord


def mp4_available() -> bool:
    """Whether imageio can write MP4 (imageio-ffmpeg installed)."""
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        return False
    return True


@in_default_style
def render_frames(record: EpisodeRecord, render: RenderConfig, method: str) -> list[np.ndarray]:
    """RGB frames ``[H, W, 3]`` of every ``render.frame_stride``-th step (the last step always included)."""
    if record.lane_graph is None:
        raise ValueError("the record has no lane graph; re-simulate with keep_details=True")
    view = episode_view(record, render.margin_m, render.context_m)
    w, h = panel_size(view, width=5.5)
    fig, ax = plt.subplots(figsize=(w, h + 0.4), dpi=100)
    draw_map(ax, record.lane_graph, view, record.reference.xy if record.reference is not None else None)
    ax.set_title(episode_title(record, method), fontsize=8)
    fig.tight_layout()
    indices = list(range(0, len(record.steps), render.frame_stride))
    if indices[-1] != len(record.steps) - 1:
        indices.append(len(record.steps) - 1)
    # Blitting: the map is rendered once; each frame restores it and draws only that instant's artists.
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)
    frame_render = render.model_copy(update={"grid_resolution_m": render.animation_grid_m})
    frames = []
    for index in indices:
        fig.canvas.restore_region(background)
        artists = draw_step(ax, record, index, frame_render, view)
        for artist in sorted(artists, key=lambda a: a.get_zorder()):
            ax.draw_artist(artist)
        frames.append(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
        for artist in artists:
            artist.remove()
    plt.close(fig)
    return frames


def write_animation(record: EpisodeRecord, path: str | Path, render: RenderConfig, method: str) -> Path:
    """Write the episode to ``path`` (.gif or .mp4 by ``render.animation``); returns the file written."""
    path = Path(path).with_suffix(f".{render.animation}")
    if render.animation == "mp4" and not mp4_available():
        raise UserError("MP4 needs imageio-ffmpeg (pip install imageio-ffmpeg) or set render.animation: gif")
    frames = render_frames(record, render, method)
    path.parent.mkdir(parents=True, exist_ok=True)
    if render.animation == "gif":
        # The last frame lingers so the ending is readable.
        durations = [1000.0 / render.fps] * (len(frames) - 1) + [1500.0]
        iio.imwrite(path, np.stack(frames), extension=".gif", duration=durations, loop=0)
    else:
        iio.imwrite(path, np.stack(frames), extension=".mp4", fps=render.fps)
    return path


def write_episode_pictures(record: EpisodeRecord, out: Path, render: RenderConfig, method: str
                           ) -> tuple[Path, Path]:
    """``out/keyframes.png`` and ``out/episode.gif`` (or .mp4) of a record made with ``keep_details=True``."""
    return key_frame_strip(record, out / "keyframes.png", render, method), write_animation(
        record, out / "episode", render, method
    )
