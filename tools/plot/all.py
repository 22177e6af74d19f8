"""Draws every figure of `platoonsim reproduce` into RESULTS_DIR/figures. matplotlib is
imported once; two forked worker processes then draw the figures (this machine has two
cores: about 2.4 s instead of 2.8 s in one process). Each fig*.py script also runs alone."""
import multiprocessing
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import fig2_trajectories  # noqa: E402
import fig3_models  # noqa: E402
import fig4_amax  # noqa: E402
import fig56_penetration  # noqa: E402
import fig7_throughput  # noqa: E402
import fig8_arterial_travel_times  # noqa: E402
import fig9_timespace  # noqa: E402
import fig10_platoons  # noqa: E402
from common import main  # noqa: E402

# the slowest first, so that the two workers finish together
FIGURES = [fig56_penetration, fig9_timespace, fig2_trajectories, fig7_throughput, fig3_models, fig4_amax,
           fig8_arterial_travel_times, fig10_platoons]


def _draw_one(args):
    index, results = args
    FIGURES[index].draw(results)


def draw(results):
    with multiprocessing.get_context("fork").Pool(2) as pool:
        pool.map(_draw_one, [(k, results) for k in range(len(FIGURES))], chunksize=1)


if __name__ == "__main__":
    main(draw)
