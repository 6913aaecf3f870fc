"""Code generation: a spec, with all its variants, as a small readable Python package.

:mod:`.env_plan` and :mod:`.scheme_module` decide what goes into ``env.py`` and each
``schemes/<variant>.py`` (reading the spec through :mod:`drlspec.resolved`), the jinja2
templates lay the modules out, and :mod:`.pyformat` writes every generated statement the
way ``ruff format`` would, so the output is ruff-formatted without ruff being a runtime
dependency. :mod:`.render` assembles and writes the package.
"""
