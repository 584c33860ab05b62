"""Every notebook's jupytext source executes without error."""
from pathlib import Path

import pytest

NB = Path(__file__).resolve().parent.parent / "notebooks"
SOURCES = sorted(NB.glob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_notebook_executes(path, tmp_path):
    jupytext = pytest.importorskip("jupytext")
    nbclient = pytest.importorskip("nbclient")
    nb = jupytext.read(path)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(NB.parent)}})
    client.execute()
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            assert out.get("output_type") != "error", out


def test_no_notebook_outputs_are_committed():
    assert not list(NB.glob("*.ipynb")), "commit the jupytext .py sources only"
