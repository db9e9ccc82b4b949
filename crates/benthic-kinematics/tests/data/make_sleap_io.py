"""Writes `sleap_io_skate1.csv` (SLEAP analysis CSV) and `sleap_io_skate1_dlc.csv` (DeepLabCut
CSV) with sleap-io itself (`sleap_io.io.csv.write_labels`, the writer SLEAP's own tools use), from
the synthetic skate of `data/synthetic/skate1_plain.csv` (pixels, y up, 720 px high frames):
predicted instances on track "skate1", y turned to image coordinates (down).

    python -m venv v && v/bin/pip install sleap-io==0.9.5
    v/bin/python crates/benthic-kinematics/tests/data/make_sleap_io.py
"""

import csv
import pathlib

import numpy as np
import sleap_io as sio
from sleap_io.io.csv import write_labels

HERE = pathlib.Path(__file__).parent
PLAIN = HERE.parents[3] / "data" / "synthetic" / "skate1_plain.csv"
PARTS = ["pelvis", "mouth", "left_foot", "right_foot"]
HEIGHT = 720.0

rows = [r for r in csv.DictReader(l for l in open(PLAIN) if not l.startswith("#"))]
skeleton = sio.Skeleton(list(PARTS))  # (it takes over the list it is given)
video = sio.Video(filename="skate1.mp4", open_backend=False)
track = sio.Track("skate1")
frames = []
for r in rows:
    num = lambda c: float(c) if c.strip() else float("nan")  # noqa: E731 (a missing point)
    pts = np.array([[num(r[f"{p}_x"]), HEIGHT - num(r[f"{p}_y"])] for p in PARTS])
    inst = sio.PredictedInstance.from_numpy(
        pts, skeleton, point_scores=np.full(len(PARTS), 0.97), score=0.93, track=track
    )
    frames.append(sio.LabeledFrame(video=video, frame_idx=int(r["frame"]), instances=[inst]))
labels = sio.Labels(labeled_frames=frames, videos=[video], skeletons=[skeleton], tracks=[track])
write_labels(labels, HERE / "sleap_io_skate1.csv", format="sleap")
write_labels(labels, HERE / "sleap_io_skate1_dlc.csv", format="dlc")
print(f"wrote {len(frames)} frames")
