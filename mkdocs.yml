site_name: subsume
site_description: Subsumption stacks of table-driven state machines, evolved in a batched 2D simulator, synthesized to FPGA
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  _hooks/
hooks:
  - docs/_hooks/api_pages.py
theme:
  name: mkdocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            show_signature_annotations: true
            separate_signature: true
            merge_init_into_class: true
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Install: install.md
  - Guide:
      - Stacks: stacks.md
      - Simulating: simulating.md
      - Worlds: worlds.md
      - Evolving: evolving.md
      - Reinforcement learning: gym.md
      - Hardware: hardware.md
      - Reliability: reliability.md
  - Design:
      - The simulator: sim.md
      - The GA: genetics.md
      - The hardware: hdl.md
      - Developing: DEVELOPING.md
      - Benchmarks: benchmarks.md
      - Decisions:
          - decisions/index.md
          - decisions/0001-measure-old-and-new-in-one-process.md
          - decisions/0002-laser-cast-per-segment-window.md
          - decisions/0003-contacts-in-compiled-code.md
          - decisions/0004-no-reference-counts-in-hot-loops.md
          - decisions/0005-parallel-ticks-claimed-in-chunks.md
          - decisions/0006-kernel-cache-digest.md
          - decisions/0007-memory-order.md
          - decisions/0008-range-noise.md
          - decisions/0009-robotenv-prebuilt-arguments.md
  - API reference:
      - The core: api/core.md
      - The simulator: api/sim.md
      - Evolution: api/genetics.md
      - Hardware: api/hdl.md
      - Gymnasium environments: api/gym.md
      - Pictures and recordings: api/viz.md
      - The command line: api/cli.md
