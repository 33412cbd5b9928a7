"""The route past one machine (docs/python.md, docs/examples/python_dask.py) as documented: the
bundled scenario split into partitions, each planned with plan_many on a worker of a
LocalCluster of 2 processes, gathered in order, equals one in-process plan_many."""
import importlib.util

import pytest

from conftest import SOURCE

pytest.importorskip("distributed")


def test_the_documented_route_on_a_local_cluster(berlin_file, capsys):
    spec = importlib.util.spec_from_file_location(
        "python_dask", SOURCE / "docs" / "examples" / "python_dask.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    assert example.main(path=str(berlin_file))
    out = capsys.readouterr().out
    assert "930 queries on 2 workers; equal to one in-process plan_many: True" in out
