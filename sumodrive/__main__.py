"""``python -m sumodrive``: the ``sumodrive`` command."""

from sumodrive.harness.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
