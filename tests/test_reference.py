"""The docs site's generated references are what the code gives, and the site builds.

``docs/reference/cli.md`` and ``config.md`` are written by ``make reference``
(:mod:`playpen.reference`) from the command line's and the config's own
declarations; a key, an option or a docstring changed without regenerating
them fails here.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from playpen.config import config_keys
from playpen.reference import PAGES, cli_page, config_page

DOCS = Path(__file__).resolve().parents[1] / "docs"


@pytest.mark.parametrize("name", sorted(PAGES))
def test_the_generated_reference_is_current(name):
    committed = (DOCS / "reference" / name).read_text()
    assert committed == PAGES[name](), f"docs/reference/{name} is stale: run `make reference`"


def test_every_config_key_and_command_is_in_the_reference():
    page = config_page()
    for key in config_keys():
        assert f"| `{key}` |" in page, key
    cli = cli_page()
    for command in ("run", "config", "explore", "learn", "evaluate", "export", "push", "sweep"):
        assert f"## playpen {command}\n" in cli
    assert "| `--set` | text, repeatable |" in cli


def test_the_readme_is_a_front_page():
    readme = (DOCS.parent / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    assert readme.index("make run") < readme.index("## ")  # the two commands first
    assert "make test" in readme.split("## ", 1)[0]


def test_the_export_commands_default_goal_is_the_exporters():
    from playpen.cli import DEFAULT_GOAL_TEXT
    from playpen.stages.export import DEFAULT_GOAL
    from playpen.stages.push import parse_point

    assert parse_point(DEFAULT_GOAL_TEXT, "--goal") == DEFAULT_GOAL
