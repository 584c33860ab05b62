# The documentation site: `make docs` (strict: a warning or a broken link fails the build).
site_name: snmotion
site_description: Svensson & Naeve (1987), the motion of a hyperplane from two views, machine-checked
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            force_inspection: true
            docstring_style: sphinx
            members_order: source
            show_root_heading: true
            heading_level: 2
nav:
  - Getting started: index.md
  - Python API: api.md
  - C API and generated code: c-api.md
  - The annotated paper: paper.md
  - Errata: errata.md
  - The reference solver and instances: reference.md
  - JSON and the command line: json.md
  - Many and noisy points: many-points.md
  - Bad input: bad-input.md
  - Performance: performance.md
  - Against OpenCV, PoseLib, COLMAP: peers.md
  - Porting: porting.md
  - Notebooks: notebooks.md
  - Architecture: architecture.md
  - Dependencies: dependencies.md
