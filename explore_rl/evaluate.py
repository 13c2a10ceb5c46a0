"""``python -m explore_rl.evaluate``: see ``explore_rl.cli.evaluate``."""

from explore_rl.cli.evaluate import main

if __name__ == "__main__":
    main()
