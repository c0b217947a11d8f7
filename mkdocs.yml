site_name: Playpen
site_description: A simulated robot learns its own actions from motor babbling, then plans with them in PDDL.
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.details
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Guide:
      - Running the experiment: guide/running.md
      - Reading the report: guide/report.md
      - Changing the experiment: guide/changing.md
      - Sweeps: guide/sweeps.md
      - Planning with the laws: guide/planning.md
      - The push task in Gymnasium: guide/gymnasium.md
      - Turning the object: guide/turning.md
      - Curious babbling: guide/curiosity.md
  - Reference:
      - Command line: reference/cli.md
      - Config: reference/config.md
      - Run folder: reference/run-folder.md
      - Perceptual features: reference/features.md
  - Architecture: architecture.md
  - Results:
      - Latest figures: results.md
      - Every measurement: benchmarks.md
      - Seeds used: seeds.md
  - History:
      - Decisions and their measurements: decisions.md
      - Pushes, change by change: history/pushes.md
      - Earlier result tables: history/results.md
