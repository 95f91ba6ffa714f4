# pre-commit hooks: the checks scripts/check-style.sh runs in CI, at the same
# versions (clang-format 14 as Debian 12 ships it; ruff as pinned there).
#   pip install pre-commit && pre-commit install
repos:
  - repo: https://github.com/pre-commit/mirrors-clang-format
    rev: v14.0.6
    hooks:
      - id: clang-format
        types_or: [c++, c]
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.8
    hooks:
      - id: ruff
      - id: ruff-format
  - repo: https://github.com/codespell-project/codespell
    rev: v2.2.2
    hooks:
      - id: codespell
        exclude: '\.png$|/Testing/Data/'
