"""The report's two renderings: Markdown beside its PNG files, HTML self-contained and escaped."""

from __future__ import annotations

from pathlib import Path

from drlspec.reproduce.document import Bullets, Heading, Image, Paragraph, Table, to_html, to_markdown

PNG = bytes.fromhex("89504e470d0a1a0a") + b"not really an image"


def _blocks(tmp_path: Path) -> list:
    image = tmp_path / "plots" / "x.png"
    image.parent.mkdir()
    image.write_bytes(PNG)
    return [
        Heading("Table <5.3>", 1),
        Paragraph("a & b"),
        Bullets(("one", "two <b>")),
        Table(("scheme", "value"), (("DRL|Ind", "<script>alert(1)</script>"),)),
        Image(image, "curves"),
    ]


def test_markdown_links_images_relative_and_escapes_table_pipes(tmp_path: Path) -> None:
    text = to_markdown(_blocks(tmp_path), tmp_path)
    assert "# Table <5.3>" in text
    assert "| DRL\\|Ind | <script>alert(1)</script> |" in text
    assert "![curves](plots/x.png)" in text


def test_html_embeds_images_and_escapes_every_text(tmp_path: Path) -> None:
    page = to_html(_blocks(tmp_path), "t")
    assert "<script>" not in page and "&lt;script&gt;" in page
    assert "<h1>Table &lt;5.3&gt;</h1>" in page and "a &amp; b" in page
    assert 'src="data:image/png;base64,iVBORw0KGgpub3Qg' in page
    assert "plots/x.png" not in page
