"""The background image writer (lighthouse/output/writer.py): results in submission order, a
bounded number of images in flight, errors handed back, and a cancel that lets the write under
way finish and drops the rest; and the batch that uses it (render) keeps no more than that."""

from __future__ import annotations

import queue
import threading

import pytest

from lighthouse.output.writer import ImageWriter
from tests.helpers import run_cli


def test_results_come_back_in_order_with_their_errors():
    w = ImageWriter(depth=2)
    for i in range(6):
        w.submit(i, (lambda i=i: i * i) if i != 3 else (lambda: 1 / 0))
    done = w.finished(wait=True)
    assert [d.key for d in done] == list(range(6))
    assert [d.value for d in done if d.error is None] == [0, 1, 4, 16, 25]
    assert isinstance(done[3].error, ZeroDivisionError)
    assert w.close() == []


class WatchedQueue(queue.Queue):
    """The writer's job queue, telling when a put was refused because it was full: the proof that
    a submit is blocked, without a sleep to guess at it."""

    def __init__(self, maxsize: int) -> None:
        super().__init__(maxsize)
        self.refused = threading.Event()

    def put(self, item, block=True, timeout=None):
        try:
            super().put(item, block, timeout)
        except queue.Full:
            self.refused.set()
            raise


def watched(w: ImageWriter) -> WatchedQueue:
    w._jobs = WatchedQueue(w._jobs.maxsize)  # the writer's own bound, whatever it is
    return w._jobs


def test_no_more_than_depth_wait_and_submit_blocks():
    w = ImageWriter(depth=2)
    jobs = watched(w)
    gate, started = threading.Event(), threading.Event()
    order = []

    def slow(i):
        started.set()
        gate.wait(30)
        order.append(f"wrote {i}")
        return "written"

    w.submit(0, lambda: slow(0))
    assert started.wait(30)  # one under way
    w.submit(1, lambda: slow(1))
    w.submit(2, lambda: slow(2))  # two waiting: the queue is full
    assert not jobs.refused.is_set()

    def fourth():
        w.submit(3, lambda: slow(3))
        order.append("took 3")

    blocked = threading.Thread(target=fourth)
    blocked.start()
    try:
        assert jobs.refused.wait(30), "a fourth image was taken while two waited and one was written"
        assert "took 3" not in order
    finally:
        gate.set()
    blocked.join(30)
    assert order.index("wrote 0") < order.index("took 3")  # a place freed only when one was written
    assert [d.key for d in w.finished(wait=True)] == [0, 1, 2, 3]
    assert w.most_in_flight == 2 + 1 + 1  # waiting + under way + the one submit was blocked on
    w.close()


def test_cancel_finishes_the_write_under_way_and_drops_the_rest():
    w = ImageWriter(depth=4)
    ran = []
    started = threading.Event()

    def job(i):
        if i == 0:
            started.set()
            assert w._cancelled.wait(30)  # under way until the cancel has come
        ran.append(i)
        return i

    for i in range(4):
        w.submit(i, lambda i=i: job(i))
    assert started.wait(30)  # the first is under way (not merely queued) when the cancel comes
    done = w.close(cancel=True)
    assert ran == [0] and [d.key for d in done] == [0] and done[0].error is None


@pytest.mark.parametrize("count", [8])
def test_a_batch_keeps_a_bounded_number_of_images_in_flight(tmp_path, monkeypatch, count):
    """render's writer never holds more than its depth waiting, whatever the batch's length: each
    write waits until a submit has been refused (the queue full), so the batch outruns the writer
    whatever the machine's load, and an unbounded queue (never refusing) fails here."""
    from lighthouse.output import writer as writer_module

    seen, queues, gave_up = [], [], threading.Event()
    real_init, real_submit = writer_module.ImageWriter.__init__, writer_module.ImageWriter.submit

    def init(self, *args, **kwargs):
        real_init(self, *args, **kwargs)
        queues.append(watched(self))

    def submit(self, key, job):
        def slow():
            if not gave_up.is_set() and not self._jobs.refused.wait(30):
                gave_up.set()  # the queue never filled: asserted below, without 30 s a job
            return job()

        real_submit(self, key, slow)
        seen.append(self.in_flight)

    monkeypatch.setattr(writer_module.ImageWriter, "__init__", init)
    monkeypatch.setattr(writer_module.ImageWriter, "submit", submit)
    for i in range(count):
        (tmp_path / f"s{i:02}.yaml").write_text("objects: [{mesh: cube}]\nrender: {size: [16, 16]}\n")
    scenes = sorted(str(p) for p in tmp_path.glob("*.yaml"))
    assert run_cli("render", *scenes, "-o", str(tmp_path / "out") + "/", "--jobs", "1") == 0
    assert len(list((tmp_path / "out").glob("*.png"))) == count
    assert len(queues) == 1 and queues[0].refused.is_set()
    assert max(seen) == writer_module.DEPTH + 2  # it filled (under way, waiting, and the blocked one)


def test_jobs_2_writes_the_bytes_and_lines_of_jobs_1(tmp_path, capsys):
    """Two worker processes, each with its own context: the same files byte for byte, the same
    lines in the same order, and a failing scene reported in its place with its exit status."""
    for i in range(9):
        colour = f"[0.8, {0.1 * i:.1f}, 0.2]"
        (tmp_path / f"s{i}.yaml").write_text(
            f"objects: [{{mesh: icosphere, detail: 2, material: {{color: {colour}}}}}]\nrender: {{size: [48, 32]}}\n"
        )
    (tmp_path / "s4.yaml").write_text("objects: [{mesh: cube, scale: -1}]\n")  # invalid: exit 2
    scenes = sorted(str(p) for p in tmp_path.glob("s*.yaml"))
    runs = {}
    for jobs in (1, 2):
        out = tmp_path / f"out{jobs}"
        code = run_cli("render", *scenes, "-o", str(out) + "/", "--jobs", str(jobs))
        printed = capsys.readouterr()
        runs[jobs] = (
            code,
            printed.out.replace(str(out), "OUT"),
            printed.err,
            {p.name: p.read_bytes() for p in out.glob("*")},
        )
    assert runs[1][0] == runs[2][0] == 2
    assert runs[1][1] == runs[2][1] and runs[1][1].count("OUT/") == 8
    assert runs[1][2] == runs[2][2] and "s4.yaml" in runs[1][2]
    assert runs[1][3] == runs[2][3] and len(runs[1][3]) == 8
