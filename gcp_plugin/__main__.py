import sys

from .cli import main

if __name__ == "__main__":  # a worker process started fresh ("spawn") imports this module too
    sys.exit(main())
