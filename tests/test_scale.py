"""Campaigns at scale (campaign/runner.py, docs/scale.md): chunks of whole lane blocks, rows equal
to single runs to round-off when a chunk runs in lanes, and the workers' kernels checked at
connect in one line."""

import json

import pytest

from auvguide.batch_lanes import WIDTH
from auvguide.campaign import runner
from auvguide.campaign.runner import MAX_CHUNK, _check_workers, chunk_rows, chunk_size_for, kernel_digest, run_row
from auvguide.campaign.spec import load_campaign
from auvguide.errors import InputError


class _Campaign:
    class spec:
        chunk_size = None


@pytest.mark.parametrize("missing, workers", [(10**5, 2), (10**6, 2), (900, 2), (100, 4), (20, 2), (3, 2)])
def test_chunks_are_whole_blocks_of_lanes(missing, workers):
    size = chunk_size_for(_Campaign, missing, workers)
    assert 1 <= size <= MAX_CHUNK
    assert size < WIDTH or size % WIDTH == 0
    if missing >= 8 * workers * MAX_CHUNK:
        assert size == MAX_CHUNK  # large campaigns: the largest chunk, every core kept busy


class _Client:
    def __init__(self, answers):
        self.answers = answers

    def run(self, function):
        return self.answers


def test_workers_with_other_kernels_are_refused_in_one_line():
    from auvguide._version import __version__

    _check_workers(_Client({"w1": (__version__, kernel_digest()), "w2": (__version__, kernel_digest())}))
    with pytest.raises(InputError) as err:
        _check_workers(_Client({"w1": (__version__, kernel_digest()), "w2": (__version__, "kernels-0123")}))
    text = str(err.value)
    assert "kernels-0123" in text and kernel_digest() in text and "\n" not in text
    with pytest.raises(InputError, match="install the same version"):
        _check_workers(_Client({"w1": ("0.0.1", kernel_digest())}))


def test_a_chunk_in_lanes_gives_the_single_runs_rows_to_round_off(monkeypatch):
    campaign = load_campaign("case1-robustness", runs=2 * WIDTH)
    ids = list(range(2 * WIDTH))
    lanes = chunk_rows(campaign, ids)
    single = [run_row(campaign, i) for i in ids]
    assert [r["run_id"] for r in lanes] == ids
    for a, b in zip(lanes, single, strict=True):
        assert a.keys() == b.keys()
        for key, value in b.items():
            if isinstance(value, str) and value.startswith("["):  # a JSON list of numbers
                value, other = json.loads(value), json.loads(a[key])
                assert other == pytest.approx(value, rel=1e-9, abs=1e-12, nan_ok=True), key
            elif isinstance(value, float):
                assert a[key] == pytest.approx(value, rel=1e-9, abs=1e-12, nan_ok=True), key
            else:
                assert a[key] == value, key
    assert runner.LANE_WIDTH == WIDTH
