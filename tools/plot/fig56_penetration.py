"""Paper Figs. 5 and 6: stop-bar measurements at 0, 50 and 100 % ACC and CACC, free road
(Fig. 5) and red light (Fig. 6). Reads penetration_detector/runs.csv and detector files."""
from common import detector_panels, main, plt, runs_matching, run_file, save

CASES = [
    ("0 %", "acc", 0, {"color": "black"}),
    ("50 % ACC", "acc", 50, {"color": "tab:blue", "ls": "--"}),
    ("100 % ACC", "acc", 100, {"color": "tab:blue"}),
    ("50 % CACC", "cacc", 50, {"color": "tab:orange", "ls": "--"}),
    ("100 % CACC", "cacc", 100, {"color": "tab:orange"}),
]


def draw(results):
    for name, downstream in (("fig5_penetration_free", "free"), ("fig6_penetration_red", "red")):
        series = []
        for label, equipped, share, style in CASES:
            run = runs_matching(results, "penetration_detector", downstream=downstream, equipped=equipped,
                                penetration=share)[0]
            det = run_file(results, "penetration_detector", run, "detector.csv")
            series.append((label, det, dict(style, marker=".", lw=0.7, ms=3)))
        fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
        detector_panels(axes, series, flow_lines=(1440, 2400, 3000))
        fig.suptitle("Stop-bar detector, %s" % ("free road" if downstream == "free" else "red light at 300 m"))
        save(fig, results, name)


if __name__ == "__main__":
    main(draw)
