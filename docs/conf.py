# Sphinx configuration of the monotower manual (Debian: python3-sphinx, python3-myst-parser, furo).
# Build: tools/docs.sh (or `cmake --build build --target docs`): HTML in build/docs/html, warnings are errors.
project = "monotower"
author = "the monotower developers"
copyright = "the monotower developers"
extensions = ["myst_parser"]
source_suffix = {".md": "markdown"}
master_doc = "index"
# The generated reference tables are included by the reference pages, not pages of their own.
exclude_patterns = ["_build", "reference/generated/*", "verification/convergence-basis-tables.md"]
myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 4  # [text](page.md#a-heading) links to a heading
html_theme = "furo"
html_title = "monotower manual"
html_static_path = []
# No network: the manual links only its own pages and public URLs, checked offline (tools/check_docs.py).
linkcheck_ignore = [r"https?://.*"]
