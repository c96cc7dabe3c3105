"""The job runners, users of the frame: a batch of scene files (batch.py), on a Dask cluster
(cluster.py), an animation's frames (sequence.py), a comparison's cells (sweep.py, split into
array-job parts by sweep_parts.py and laid out by comparison.py), and check --spaces
(space_check.py)."""
