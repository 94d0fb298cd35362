"""The README and docs/: every relative link and image resolves, the README links every page of
docs/, and the generated pages (docs/generate.py) are what the generator writes."""

import dataclasses
import importlib.util
import re
from pathlib import Path

import pytest

TOP = Path(__file__).resolve().parent.parent
PAGES = [TOP / "README.md", *sorted((TOP / "docs").glob("*.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
RUN = re.compile(r"(?:ros2_ws/run|\"\$ws/run\"|ros2 run)\s+`?(\w+)\s+(\w+)")
"""A command line ``ros2_ws/run <package> <tool>`` (``ros2 run``, main.sh's ``"$ws/run"``),
wrapped or not."""
COMMANDS = [*PAGES, TOP / "ros2_ws" / "main.sh"]


def anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces -> '-'."""
    heads = re.findall(r"^#+ (.+)$", page.read_text(), flags=re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in heads}


def links(page: Path) -> list[str]:
    return [t for t in LINK.findall(page.read_text()) if not re.match(r"[a-z]+://", t)]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(TOP).as_posix())
def test_every_relative_link_and_image_resolves(page):
    for target in links(page):
        path, _, anchor = target.partition("#")
        resolved = (page.parent / path).resolve() if path else page
        assert resolved.exists(), f"{page.name}: {target} does not exist"
        if anchor:
            assert anchor in anchors(resolved), f"{page.name}: no heading #{anchor} in {path}"


def test_the_readme_links_every_page_of_docs():
    linked = {(TOP / t.partition("#")[0]).resolve() for t in links(TOP / "README.md")}
    assert set(PAGES[1:]) <= linked


def test_a_broken_link_is_found(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("# Title\n[there](missing.md) [here](#title) [nowhere](#none)\n")
    assert links(page) == ["missing.md", "#title", "#none"]
    assert not (tmp_path / "missing.md").exists()
    assert "title" in anchors(page) and "none" not in anchors(page)


def runs(path: Path) -> set[tuple[str, str]]:
    return set(RUN.findall(path.read_text()))


def installed(package: str, tool: str) -> bool:
    """Whether colcon installed ``tool`` as one of ``package``'s executables (what ``ros2 run``
    and ``ros2_ws/run`` run)."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix

    try:
        prefix = Path(get_package_prefix(package))
    except PackageNotFoundError:
        return False
    return (prefix / "lib" / package / tool).is_file()


@pytest.mark.parametrize("path", COMMANDS, ids=lambda p: p.relative_to(TOP).as_posix())
def test_every_documented_run_names_an_installed_executable(path):
    ours = {(p, t) for p, t in runs(path) if p.startswith("freegait")}  # not rviz2's and such
    missing = sorted(f"{p} {t}" for p, t in ours if not installed(p, t))
    assert not missing, f"{path.name}: ros2_ws/run {missing}"


def test_a_run_of_a_tool_that_moved_is_found(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(
        "`ros2_ws/run freegait_learner\nphysics --seeds 3` and `ros2_ws/run freegait_lab physics`;"
        ' in a script, "$ws/run" freegait_sim sim_node; ros2 run freegait_gait heading\n'
    )
    assert runs(page) == {("freegait_learner", "physics"), ("freegait_lab", "physics"),
                          ("freegait_sim", "sim_node"), ("freegait_gait", "heading")}  # fmt: skip
    assert not installed("freegait_learner", "physics") and installed("freegait_lab", "physics")
    assert not installed("no_such_package", "physics")


def generator():
    spec = importlib.util.spec_from_file_location("generate", TOP / "docs" / "generate.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_node_reference_and_the_graph_picture_are_what_the_generator_writes():
    gen = generator()
    assert gen.stale() == [], "run: source ros2_ws/env.sh && python docs/generate.py"


def test_the_reference_lists_every_parameter_and_topic_and_goes_stale_when_one_changes(
    monkeypatch,
):
    gen = generator()
    text = gen.reference()
    for _, _, classes in gen.NODES.values():
        for cls in classes:
            for f in dataclasses.fields(cls):
                assert f"| `{f.name}` |" in text and gen.cell(f.metadata["doc"]) in text
    for topic, kind in gen.contract.TYPES.items():
        assert f"| `{topic}` | `{kind}` |" in text
    monkeypatch.setitem(gen.contract.NOTES, gen.contract.TERRAIN, "changed")
    assert gen.DOCS / "reference.md" in gen.stale()
