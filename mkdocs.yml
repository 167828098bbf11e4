# The documentation site: `mkdocs build --strict` (tests/python/test_docs.py builds it
# with warnings as errors); the API reference comes from the docstrings (mkdocstrings),
# read from the package's sources and the extension's generated stubs (python/harmonav/_core/*.pyi).
site_name: harmonav
site_description: Vision-based mobile robot navigation with stable adaptive fuzzy tracking controllers designed by harmony search
repo_url: https://github.com/harmonav/harmonav
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Guides:
      - Paper to code: paper-map.md
      - Design: design.md
      - Navigation: navigation.md
      - Controller files: controller-format.md
      - MCAP logs: mcap.md
      - Gymnasium environment: gym.md
      - Installs and wheels: wheels.md
      - Bad input, limits, threads, Ctrl-C: robustness.md
      - Benchmarks: benchmarks.md
      - Repeated code: duplicates.md
  - The robot:
      - Robot: robot.md
      - Firmware: firmware.md
      - Protocol: protocol.md
  - API reference:
      - harmonav.fuzzy: api/fuzzy.md
      - harmonav.control: api/control.md
      - harmonav.sim: api/sim.md
      - harmonav.optim: api/optim.md
      - harmonav.design: api/design.md
      - harmonav.vision: api/vision.md
      - harmonav.robot: api/robot.md
      - harmonav.nav: api/nav.md
      - harmonav.mcap: api/mcap.md
      - harmonav.gym: api/gym.md
      - harmonav.plots: api/plots.md
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: false
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
validation:
  links:
    not_found: warn
    anchors: warn
