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
