# The documentation site: `make docs` (strict: a warning or a broken link fails the build).
site_name: snmotion
site_description: Svensson & Naeve (1987), the motion of a hyperplane from two views, machine-checked
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
exclude_docs: |
  hooks.py
  check_site.py
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
plugins:
  - search
  - mkdocs-jupyter:
      include: ["notebooks/*.py"]
      execute: true
      allow_errors: false
      include_source: true
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            force_inspection: true
            docstring_style: sphinx
            members_order: source
            filters: ["!^_"]
            show_root_heading: true
            heading_level: 2
hooks:
  - docs/hooks.py
extra_javascript:
  - assets/mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full
nav:
  - Getting started: index.md
  - Python API: api.md
  - C API and generated code: c-api.md
  - Code generation: codegen.md
  - The annotated paper: paper.md
  - Errata: errata.md
  - The reference solver and instances: reference.md
  - JSON and the command line: json.md
  - Many and noisy points: many-points.md
  - Robust estimation (RANSAC): robust.md
  - Accuracy: accuracy.md
  - Bad input: bad-input.md
  - Performance: performance.md
  - Against OpenCV, PoseLib, COLMAP: peers.md
  - Porting: porting.md
  - Notebooks:
      - notebooks.md
      - The problem and the lemma: notebooks/01_problem_and_lemma.py
      - Reformulation: notebooks/02_reformulation.py
      - Pure rotation: notebooks/03_pure_rotation.py
      - Translation, circle and ellipse: notebooks/04_translation_circle_ellipse.py
      - Classification: notebooks/05_classification.py
      - Errata: notebooks/06_errata.py
      - The generated solvers: notebooks/07_generated_solvers.py
  - Architecture: architecture.md
  - Dependencies: dependencies.md
