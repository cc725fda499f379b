site_name: riskplan
site_description: Risk-aware planning in interactive traffic - TRTP prediction, a risk potential field, MPCC, SUMO closed loop
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  hooks/
hooks:
  - docs/hooks/config_reference.py
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
nav:
  - Home: index.md
  - Getting started: usage.md
  - Architecture: architecture.md
  - The method: method.md
  - Results:
      - Overview: results/index.md
      - Closed loop: results/closed-loop.md
      - Prediction: results/prediction.md
      - Real driving: results/real-driving.md
  - Configuration reference: reference/configuration.md
  - Changelog: changelog.md
