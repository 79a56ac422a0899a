"""The peers on our own vector env, with our fast recipes' settings: ``bench/peers.py --vec``.

    python bench/peers_vec.py --tasks task1 task2 task3 complex --seeds 5 --jobs 1

writes ``docs/results/peers_vec.json``; see ``bench/peers.py`` for what is run and matched.
"""

import sys

from peers import main

if __name__ == "__main__":
    main([*sys.argv[1:], "--vec"])
