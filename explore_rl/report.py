"""``python -m explore_rl.report``: see ``explore_rl.cli.report``."""

from explore_rl.cli.report import main

if __name__ == "__main__":
    main()
