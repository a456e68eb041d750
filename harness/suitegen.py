"""``python -m harness.suitegen``: regenerate every suite file (the name each suite file's header
gives). The generator itself is ``harness.maps.suitegen``."""

from harness.maps.suitegen import main

if __name__ == "__main__":
    main()
