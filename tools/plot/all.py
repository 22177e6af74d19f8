"""Draws every figure of `platoonsim reproduce` into RESULTS_DIR/figures (one process, so
matplotlib is imported once). Each fig*.py script also runs on its own."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import fig2_trajectories  # noqa: E402
import fig3_models  # noqa: E402
import fig4_amax  # noqa: E402
import fig56_penetration  # noqa: E402
import fig7_throughput  # noqa: E402
from common import main  # noqa: E402


def draw(results):
    for module in (fig2_trajectories, fig3_models, fig4_amax, fig56_penetration, fig7_throughput):
        module.draw(results)


if __name__ == "__main__":
    main(draw)
