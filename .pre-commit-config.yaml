# pre-commit hooks: the checks CI runs on every commit (scripts/test.sh runs them all, with the tests).
# Local hooks on the project's own venv (scripts/setup.sh dev), so the versions are the ones
# pyproject.toml / constraints.txt pin and nothing is fetched. Install: `pre-commit install`.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check (lint, complexity, statement count)
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy (strict, service/ and tests/)
        entry: .venv/bin/mypy
        language: system
        pass_filenames: false
        files: ^(service/|tests/|scripts/export_openapi\.py$|pyproject\.toml$)
      - id: changelog
        name: CHANGELOG.md has an Unreleased section
        entry: 'grep -q "^## \[Unreleased\]" CHANGELOG.md'
        language: system
        pass_filenames: false
        files: ^CHANGELOG\.md$
      - id: openapi-drift
        name: openapi.yaml matches the app
        entry: .venv/bin/python -m pytest -q -p no:cacheprovider tests/unit/api/test_openapi.py
        language: system
        pass_filenames: false
        files: ^(service/gmmgrasp/(schemas|api/|boundary/)|openapi\.yaml$)
