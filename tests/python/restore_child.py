"""Child process of test_concurrency_determinism.py: loads both FMUs afresh (its own
extraction), restores a coupled mission from two serialized FMU-state files, steps it N
times and prints every snapshot (all Real outputs of both FMUs) as hex, one line a step.

Usage: restore_child.py DIST PLANT_STATE CTRL_STATE T0 H N"""

import sys
import tempfile

sys.path.insert(0, __import__("os").path.dirname(__file__))

from fmpy import extract, read_model_description  # noqa: E402

from conftest import IDS, Raw  # noqa: E402
from coupling import Mission  # noqa: E402


def main():
    dist, ps, cs, t0, h, n = (
        sys.argv[1],
        sys.argv[2],
        sys.argv[3],
        float.fromhex(sys.argv[4]),
        float(sys.argv[5]),
        int(sys.argv[6]),
    )
    tmp = tempfile.mkdtemp(prefix="restore_child_")
    raws = {}
    for i in IDS:
        fmu = f"{dist}/{i}.fmu"
        raws[i] = Raw(i, extract(fmu, unzipdir=f"{tmp}/{i}"), read_model_description(fmu))
    m = Mission(raws, name="child", states=(open(ps, "rb").read(), open(cs, "rb").read(), t0))
    for _ in range(n):
        assert m.step(h) == (0, 0)
        print(m.snapshot().hex())
    m.free()


if __name__ == "__main__":
    main()
