# The documentation site: `mkdocs build --strict` (tests/test_docs_site.py runs it), `mkdocs serve` to browse.
site_name: depthbench
site_description: Benchmark of depth-tracking guidance laws and pitch controllers for torpedo AUVs
docs_dir: docs
site_dir: site
repo_url: null
exclude_docs: |
  _hooks.py
hooks:
  - docs/_hooks.py
theme:
  name: mkdocs
  navigation_depth: 3
validation:
  nav:
    omitted_files: info  # a new page outside the nav is listed, not an error
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            heading_level: 2
# pages that do not exist yet are dropped from the nav by docs/_hooks.py (on_config)
nav:
  - Home: index.md
  - Results: results.md
  - Using depthbench:
      - Commands, keys and files: usage.md
      - Reports: report.md
      - Notebooks and export: notebooks.md
      - Scaling out and resuming: scaling.md
      - Usage errors: errors.md
  - Methods and evidence:
      - What is inside: inside.md
      - Add your own method: plugins.md
      - Claims ledger: claims.md
      - Equal-budget tuning: tuning.md
      - Populations: populations.md
      - Performance: performance.md
      - References, model and assumptions: references.md
  - API reference: api.md
