"""Drawing an MPE environment as MPE2's SimpleEnv.draw does: a 700 × 700 white screen, every
entity (agents first, then landmarks) a disc of radius size × 350 pixels in its colour × 200
with a one-pixel black border, the camera fitted to the farthest entity (x and y divided by max
|coordinate|, × 0.9, y up), and, drawn with each agent that speaks, a line "<agent> sends
<word>" at the bottom left ("_" for silence, the letter of a discrete word, or its numbers with
continuous actions). With dynamic_rescaling the radii are × 0.9 · original range / range, the
original range that of the first episode's start (MPE2 takes its constructor's unseeded reset).

- Colours are MPE2's per scenario (its reset_world's, goal- and holder-dependent ones
  included): the C++ scenario's colour() and visible(), which `coral mpe play --png` draws with
  too. collect_treasure's collected treasures are not drawn (MPE2 skips them too).
- With pygame importable, the picture is drawn with pygame's own calls as MPE2 draws it, pixel
  for pixel, the text in MPE2's secrcode.ttf when the mpe2 package is installed (it ships with
  MPE2 only), else in pygame's default font. Without pygame, rgb_array is drawn by numpy (the
  same discs and borders, antialiasing aside, and no text) and "human" is refused.
- render_mode "human" opens a pygame window (headless under SDL_VIDEODRIVER=dummy), shows the
  frame and keeps the metadata's render_fps, as MPE2 does.
"""
import importlib.util
import os

import numpy as np

WIDTH = HEIGHT = 700
ALPHABET = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
USE_PYGAME = True  # False draws with numpy even when pygame is importable (tests)
_pygame = None


def pygame_module():
    """pygame, imported on first use (without its greeting), or None when it is not installed."""
    global _pygame
    if _pygame is None:
        os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
        try:
            import pygame
            import pygame.freetype  # noqa: F401
            _pygame = pygame
        except ImportError:
            _pygame = False
    return _pygame or None


def words(spec, comm):
    """{agent index: the line MPE2 writes for it, "<name> sends <word>   "} of the agents that
    speak."""
    lines = {}
    for i, agent in enumerate(spec.agents):
        if spec.silent[i]:
            continue
        c = comm[i]
        if np.all(c == 0):
            word = "_"
        elif spec.continuous:
            word = "[" + ",".join(f"{x:.2f}" for x in c) + "]"
        else:
            word = ALPHABET[int(np.argmax(c))]
        lines[i] = f"{agent} sends {word}   "
    return lines


class Renderer:
    """Draws one environment's frames; "human" also shows them in a pygame window."""

    def __init__(self, spec, render_mode, dynamic_rescaling, fps):
        self.spec, self.mode, self.dynamic, self.fps = spec, render_mode, dynamic_rescaling, fps
        self.original_range = None  # the first episode's start, MPE2's original_cam_range
        self.window = self.clock = self.font = None
        if render_mode == "human" and pygame_module() is None:
            raise ImportError(f"{spec.module}: render_mode='human' opens a pygame window, and "
                              "pygame is not installed (pip install pygame); render_mode="
                              "'rgb_array' draws without it")

    def start(self, positions):
        """A new episode begins at `positions` (M, 2): fixes the original camera range once."""
        if self.original_range is None:
            self.original_range = float(np.max(np.abs(positions)))

    def frame(self, positions, comm, colours):
        """The picture of the entities at `positions` as an (H, W, 3) uint8 array; `colours` is
        the core's (colour (M, 3), shown (M,))."""
        colour, shown = colours
        visible = positions[shown]
        cam = float(np.max(np.abs(visible))) if visible.size else 1.0
        cam = cam or 1.0
        scale = 0.9 * (self.original_range or cam) / cam
        discs = []  # (colour, x, y, radius, entity) in drawing order: agents, then landmarks
        for m in np.flatnonzero(shown):
            x, y = float(positions[m, 0]), -float(positions[m, 1])
            x = (x / cam) * WIDTH // 2 * 0.9 + WIDTH // 2
            y = (y / cam) * HEIGHT // 2 * 0.9 + HEIGHT // 2
            radius = self.spec.sizes[m] * 350 * (scale if self.dynamic else 1)
            discs.append((colour[m] * 200, x, y, radius, m))
        pygame = pygame_module() if USE_PYGAME else None
        if pygame is None:
            return _numpy_frame(discs)
        lines = words(self.spec, comm)
        if lines and self.font is None:
            pygame.freetype.init()
            self.font = pygame.freetype.Font(_mpe2_font(), 24)
        surface = pygame.Surface((WIDTH, HEIGHT))
        surface.fill((255, 255, 255))
        line = 0
        for fill, x, y, radius, m in discs:
            pygame.draw.circle(surface, fill, (x, y), radius)
            pygame.draw.circle(surface, (0, 0, 0), (x, y), radius, 1)
            if m in lines:  # an agent's line is drawn with it, under the entities after it
                self.font.render_to(surface, (WIDTH * 0.05, HEIGHT * 0.95 - HEIGHT * 0.05 * line),
                                    lines[m], (0, 0, 0))
                line += 1
        return np.transpose(np.array(pygame.surfarray.pixels3d(surface)), (1, 0, 2))

    def show(self, image):
        """Shows `image` in the window (opened on first use), at the metadata's render_fps."""
        pygame = pygame_module()
        if self.window is None:
            # An icon of our own before set_mode: pygame 2.1 (Debian 12's) otherwise loads its
            # default icon from a path it has already freed (a use-after-free AddressSanitizer
            # reports in display.set_mode).
            icon = pygame.Surface((32, 32))
            icon.fill((89, 89, 217))  # MPE's agent blue, 0.35/0.35/0.85
            pygame.display.set_icon(icon)
            try:
                self.window = pygame.display.set_mode((WIDTH, HEIGHT))
            except pygame.error as error:
                raise RuntimeError(f"{self.spec.module}: render_mode='human' cannot open a "
                                   f"window ({error}); without a display set "
                                   "SDL_VIDEODRIVER=dummy") from None
            pygame.display.set_caption(self.spec.module)
            self.clock = pygame.time.Clock()
        pygame.surfarray.blit_array(self.window, np.transpose(image, (1, 0, 2)))
        pygame.event.pump()
        pygame.display.flip()
        self.clock.tick(self.fps)

    def close(self):
        if self.window is not None:
            pygame_module().display.quit()
            self.window = None


def _mpe2_font():
    """MPE2's secrcode.ttf when the mpe2 package is installed (found without importing it), so
    that the text is drawn as MPE2 draws it; else None, pygame's default font."""
    try:
        spec = importlib.util.find_spec("mpe2")
    except (ImportError, ValueError):
        return None
    for folder in (spec.submodule_search_locations or []) if spec else []:
        path = os.path.join(folder, "_mpe_utils", "secrcode.ttf")
        if os.path.isfile(path):
            return path
    return None


def _numpy_frame(discs):
    image = np.full((HEIGHT, WIDTH, 3), 255, dtype=np.uint8)
    for fill, x, y, radius, _ in discs:
        x0, x1 = max(int(x - radius) - 1, 0), min(int(x + radius) + 2, WIDTH)
        y0, y1 = max(int(y - radius) - 1, 0), min(int(y + radius) + 2, HEIGHT)
        if x0 >= x1 or y0 >= y1:
            continue
        py, px = np.mgrid[y0:y1, x0:x1]
        d = np.hypot(px + 0.5 - x, py + 0.5 - y)
        block = image[y0:y1, x0:x1]
        block[d <= radius] = np.clip(fill, 0, 255).astype(np.uint8)
        block[(d <= radius) & (d > radius - 1)] = 0
    return image
