"""animate.py: an animation of a sphWaveFoam case, the view of openCase.py at every written time.

    pvbatch etc/paraview/animate.py CASE [options]      (on Debian: etc/paraview/pvrun)

Options (after CASE):
    -o DIR          where the frames and the movie go (default CASE/postProcessing/paraview)
    -fps N          frames per second of the movie (default 10)
    -every N        every N-th written time only (default 1: all)
    -start T, -end T    the times to animate [s] (default: all)
    -size W H, -field NAME, -range LO HI    as openCase.py

Writes DIR/frames/frame_0000.png ... (one per written time) and, when ffmpeg is on PATH,
DIR/<case>.mp4 (H.264, or MPEG-4 part 2 where libx264 is missing). The colour range is
fixed over the run (openCase.py's), so the colours of two frames compare.
"""

import glob
import os
import shutil
import subprocess
import sys

try:
    here = os.path.dirname(os.path.abspath(__file__))
except NameError:   # run by a GUI that does not set __file__
    here = os.path.join(os.getcwd(), "etc", "paraview")
sys.path.insert(0, here)
import openCase  # noqa: E402  (the view itself)

from paraview import simple as pv  # noqa: E402


def parse(argv):
    own = {"o": None, "fps": 10, "every": 1, "start": None, "end": None}
    need = {"o": 1, "fps": 1, "every": 1, "start": 1, "end": 1}
    passOn = []
    i = 0
    while i < len(argv):
        a = argv[i].lstrip("-") if argv[i].startswith("-") and len(argv[i]) > 1 else None
        if a in ("h", "help"):
            sys.stdout.write(__doc__)
            sys.exit(0)
        if a in need:
            if i + 1 >= len(argv):
                openCase.usage(argv[i] + " needs a value")
            v = argv[i + 1]
            try:
                own[a] = v if a == "o" else (int(v) if a in ("fps", "every") else float(v))
            except ValueError:
                openCase.usage(argv[i] + ": not a number: " + v)
            i += 2
        else:
            passOn.append(argv[i])
            i += 1
    if own["fps"] < 1 or own["every"] < 1:
        openCase.usage("-fps and -every must be at least 1")
    case, opts = openCase.parseArguments(passOn)
    if opts["o"] or opts["state"]:
        openCase.usage("-o is the output folder here; -state belongs to openCase.py")
    return case, opts, own


def encode(frames, fps, movie):
    """The frames as a movie with ffmpeg; returns the movie's path or None."""
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        print("animate.py: no ffmpeg on PATH: frames only (Debian: sudo apt-get install ffmpeg)")
        return None
    pattern = os.path.join(frames, "frame_%04d.png")
    pad = "pad=ceil(iw/2)*2:ceil(ih/2)*2"   # H.264 with yuv420p needs even sizes
    for codec in (["-c:v", "libx264", "-crf", "20"], ["-c:v", "mpeg4", "-q:v", "3"]):
        cmd = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(fps), "-i", pattern,
               *codec, "-pix_fmt", "yuv420p", "-vf", pad, movie]
        if subprocess.run(cmd).returncode == 0:
            return movie
    print("animate.py: ffmpeg could not encode the frames; they are in " + frames)
    return None


def main(argv):
    case, opts, own = parse(argv)
    pvdFile = openCase.findPvd(case)
    view, reader, times = openCase.setUpView(pvdFile, opts)
    chosen = [t for t in times
              if (own["start"] is None or t >= own["start"] - 1e-12) and (own["end"] is None or t <= own["end"] + 1e-12)]
    chosen = chosen[::own["every"]]
    if not chosen:
        openCase.usage("no written time in the range asked for (the case has " + str(len(times)) + ")")

    out = os.path.abspath(own["o"] or os.path.join(case, "postProcessing", "paraview"))
    frames = os.path.join(out, "frames")
    os.makedirs(frames, exist_ok=True)
    for old in glob.glob(os.path.join(frames, "frame_*.png")):
        os.remove(old)   # frames of an earlier, longer animation would join the movie

    scene = pv.GetAnimationScene()
    for k, t in enumerate(chosen):
        scene.AnimationTime = t
        view.ViewTime = t
        pv.SaveScreenshot(os.path.join(frames, "frame_%04d.png" % k), view, ImageResolution=list(opts["size"]))
        if k % 10 == 0 or k == len(chosen) - 1:
            print("animate.py: frame %d of %d, t = %g s" % (k + 1, len(chosen), t))
    print("animate.py: %d frames in %s" % (len(chosen), frames))
    movie = encode(frames, own["fps"], os.path.join(out, os.path.basename(os.path.dirname(pvdFile)) + ".mp4"))
    if movie:
        print("animate.py: movie " + movie + " (%d frames at %d per second)" % (len(chosen), own["fps"]))


if __name__ == "__main__":
    main(sys.argv[1:])
