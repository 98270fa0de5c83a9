#!/usr/bin/env python3
"""Turns a report folder's markdown (DIR/report.md) and the PNG images it references into one self-contained
DIR/report.html: images embedded as base64 data URIs, the style inline, no scripts, no network, so the page opens
from anywhere (a mail attachment, a CI artefact). Used by `gvins scenario`, `gvins eval --report` and
`gvins montecarlo` (tools/report/draw_report.py calls make_html()).

    python3 tools/report/make_html.py DIR [--markdown report.md] [--html report.html]

Exit codes: 0 written; 2 bad input (missing markdown or image, a remote reference); 3 python3-markdown missing.
"""
import argparse
import base64
import html
import os
import re
import sys

STYLE = """
body { font-family: "DejaVu Sans", Arial, sans-serif; max-width: 1180px; margin: 24px auto; padding: 0 16px;
       color: #1a1a1a; line-height: 1.45; }
h1 { font-size: 1.6em; border-bottom: 2px solid #444; padding-bottom: 4px; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #bbb; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 3px 9px; }
th { background: #eee; }
tr:nth-child(even) td { background: #f7f7f7; }
img { max-width: 100%; display: block; margin: 0.4em 0; border: 1px solid #ddd; }
code { background: #f2f2f2; padding: 0 3px; }
"""

MIME = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".svg": "image/svg+xml"}


class ReportError(Exception):
    """Bad input: the message names the file."""


def _embed_images(body, folder):
    """Replaces every <img src="NAME"> by a data URI of folder/NAME; refuses remote or missing images."""
    embedded = []

    def replace(match):
        src = html.unescape(match.group(2))
        if re.match(r"^[a-z][a-z0-9+.-]*:|^//", src, re.I):
            if src.startswith("data:"):
                return match.group(0)
            raise ReportError(f"image {src!r}: not a local file (the page must need no network)")
        path = os.path.normpath(os.path.join(folder, src))
        ext = os.path.splitext(path)[1].lower()
        if ext not in MIME:
            raise ReportError(f"image {path}: unsupported type (png, jpg, svg)")
        if not os.path.isfile(path):
            raise ReportError(f"image {path}: no such file (referenced by the markdown)")
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        embedded.append(src)
        return f'{match.group(1)}data:{MIME[ext]};base64,{data}{match.group(3)}'

    body = re.sub(r'(<img\b[^>]*?\bsrc=")([^"]*)(")', replace, body)
    return body, embedded


def _check_self_contained(page):
    """Raises ReportError when the page would load anything: a src/href that is not a data URI or an anchor."""
    for attr, value in re.findall(r'\b(src|href)\s*=\s*"([^"]*)"', page):
        if attr == "src" and not value.startswith("data:"):
            raise ReportError(f"{attr}={value!r} is not embedded")
        if attr == "href" and re.match(r"^[a-z][a-z0-9+.-]*:|^//", value, re.I) and not value.startswith("data:"):
            raise ReportError(f"link {value!r} leaves the page")
    if re.search(r"<(link|script|iframe|object|embed)\b", page, re.I) or re.search(r"@import|url\(", page, re.I):
        raise ReportError("the page would load an external resource")


def make_html(folder, markdown_name="report.md", html_name=None):
    """Writes folder/<html_name> (default: the markdown's name with .html) from folder/<markdown_name>; returns its
    path. Raises ReportError for bad input and ImportError when python3-markdown is missing."""
    import markdown  # Debian: python3-markdown

    md_path = os.path.join(folder, markdown_name)
    if not os.path.isfile(md_path):
        raise ReportError(f"{md_path}: no such file")
    with open(md_path, encoding="utf-8") as f:
        text = f.read()
    body = markdown.markdown(text, extensions=["tables", "fenced_code", "sane_lists"], output_format="html")
    body, _ = _embed_images(body, folder)
    title_match = re.search(r"^#\s+(.+)$", text, re.M)
    title = html.escape(title_match.group(1).strip() if title_match else markdown_name)
    page = (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n<title>{title}</title>\n'
            f"<style>{STYLE}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n")
    _check_self_contained(page)
    out = os.path.join(folder, html_name or os.path.splitext(markdown_name)[0] + ".html")
    partial = out + ".partial"  # whole or not at all, as every gvins output
    with open(partial, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(partial, out)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="the report folder")
    parser.add_argument("--markdown", default="report.md", help="markdown file in DIR (default report.md)")
    parser.add_argument("--html", default=None, help="output file in DIR (default: the markdown name, .html)")
    args = parser.parse_args(argv)
    try:
        print(make_html(args.dir, args.markdown, args.html))
    except ImportError as e:
        print(f"python3-markdown is not installed ({e}; Debian: apt-get install python3-markdown, "
              "or tools/setup_debian.sh)", file=sys.stderr)
        return 3
    except ReportError as e:
        print(f"make_html: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
