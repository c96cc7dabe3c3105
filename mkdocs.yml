# The documentation site (make docs: mkdocs build --strict -d site). Pages are docs/*.md; the
# gallery page and its images are rendered at build time from the example scenes by
# docs/hooks/gallery.py, and the API reference (docs/api.md) is read from the docstrings by
# mkdocstrings. tests/docs/test_site.py opens every page of the built site in a headless browser.
site_name: lighthouse
site_description: YAML scenes rendered headless with the classic lighting models, measured against an exact reference.
docs_dir: docs
strict: true

# The files in docs/ that are not part of the site: the build's own hooks. Everything else that
# is not Markdown (images/, jobs/ and scene.schema.json) is copied as it is, so pages link to it.
exclude_docs: |
  hooks/

# Under --strict each of these warnings fails the build: a link to a missing page or file, a
# link to a missing anchor, a link that is neither, and a page left out of the nav.
validation:
  omitted_files: warn
  not_found: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  # No web fonts: the site (and its browser test) loads nothing from outside its own folder.
  font: false
  features:
    - content.code.copy
    - navigation.sections
    - navigation.top
    - search.highlight
  palette:
    - scheme: default
      toggle: {icon: material/brightness-7, name: Dark mode}
    - scheme: slate
      toggle: {icon: material/brightness-4, name: Light mode}

extra_css:
  - stylesheets/gallery.css

hooks:
  - docs/hooks/gallery.py

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.superfences

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            show_signature_annotations: true
            separate_signature: true
            merge_init_into_class: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2

nav:
  - Getting started:
      - index.md
      - mistakes.md
  - Scene files: scenes.md
  - Guides:
      - lighting.md
      - area-lights.md
      - shadows.md
      - npr.md
      - custom-models.md
      - meshes.md
      - animation.md
      - comparison.md
      - batches.md
  - Commands: commands.md
  - Python API:
      - python.md
      - Reference: api.md
  - Gallery: gallery.md
  - Measurements:
      - accuracy.md
      - performance.md
  - Reliability: reliability.md
  - Contributing:
      - contributing.md
      - conventions.md
      - testing.md
