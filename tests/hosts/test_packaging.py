"""The Python package builds as a user installs it and leaves the source tree as it was: no
build/ and no *.egg-info beside the sources (pyproject.toml's flit_core backend), and the wheel
holds the package and the `fullcar-dask` command."""

import pathlib
import subprocess
import sys
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
PYTHON = ROOT / "python"


def tree():
    return sorted(str(p.relative_to(PYTHON)) for p in PYTHON.rglob("*")
                  if "__pycache__" not in p.parts)


def test_building_the_wheel_leaves_the_source_tree_clean(tmp_path):
    before = tree()
    # What `pip install ./python` does, without reaching a registry (the backend is in the venv).
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                        "--quiet", str(PYTHON), "-w", str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert tree() == before, set(tree()) ^ set(before)
    assert not (PYTHON / "build").exists() and not list(PYTHON.glob("*.egg-info"))
    (wheel,) = tmp_path.glob("fullcar_dask-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "fullcar_dask/worker.py" in names
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    scripts = zipfile.ZipFile(wheel).read(entry).decode().replace(" ", "")
    assert "fullcar-dask=fullcar_dask.__main__:main" in scripts
