"""``python -m explore_rl.train``: see ``explore_rl.cli.train``."""

from explore_rl.cli.train import main

if __name__ == "__main__":
    main()
