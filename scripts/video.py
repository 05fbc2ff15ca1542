#!/usr/bin/env python3
"""Renders a walk viewer page (gaitopt replay/view --html) to a video: MP4 (H.264) or GIF.

    video.py PAGE OUT --format mp4|gif --fps N [--width W --height H]

The frames are the page itself in headless Chromium (scripts/cdp.py), set to times k / fps for
k = 0 .. floor(duration * fps): the same poses from trajectory.csv the viewer shows, with the
time and step number in the frame; ffmpeg encodes them. Exit 2 on bad input or a missing tool.
"""
import argparse
import math
import os
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cdp import Browser, BrowserError  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("page")
    parser.add_argument("out")
    parser.add_argument("--format", choices=("mp4", "gif"), required=True)
    parser.add_argument("--fps", type=float, default=30)
    parser.add_argument("--width", type=int, default=800)
    parser.add_argument("--height", type=int, default=500)
    a = parser.parse_args()
    if not shutil.which("ffmpeg"):
        sys.stderr.write("ffmpeg not found: apt-get install ffmpeg\n")
        return 2
    try:
        browser = Browser(a.width, a.height)
    except BrowserError as e:
        sys.stderr.write("%s\n" % e)
        return 2
    with browser:
        browser.open(pathlib.Path(os.path.abspath(a.page)).as_uri() + "#paused",
                     "document.getElementById('gaitopt-viewer').getAttribute('data-ready')")
        duration = browser.evaluate("gaitoptViewer.duration")
        frames = int(math.floor(duration * a.fps + 1e-9)) + 1
        encode = ["ffmpeg", "-loglevel", "error", "-f", "image2pipe", "-framerate", "%g" % a.fps, "-c:v", "png",
                  "-i", "-"]
        if a.format == "mp4":
            encode += ["-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
                       "-f", "mp4", a.out]
        else:
            encode += ["-vf", "split[a][b];[a]palettegen=max_colors=96[p];[b][p]paletteuse=dither=none",
                       "-loop", "0", "-f", "gif", a.out]
        ffmpeg = subprocess.Popen(encode, stdin=subprocess.PIPE)
        try:
            for k in range(frames):
                browser.evaluate("gaitoptViewer.setTime(%r)" % (k / a.fps))
                ffmpeg.stdin.write(browser.screenshot())
        finally:
            ffmpeg.stdin.close()
        if ffmpeg.wait() != 0:
            sys.stderr.write("ffmpeg failed on %s\n" % a.out)
            return 1
        if browser.errors:
            sys.stderr.write("the page reported errors: %s\n" % browser.errors)
            return 1
    print("%d frames at %g fps (%.2f s)" % (frames, a.fps, frames / a.fps))
    return 0


if __name__ == "__main__":
    sys.exit(main())
