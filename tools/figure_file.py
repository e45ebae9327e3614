"""Where a plot script writes its PNG: `-o FILE` if given, else the input file's name without `.h5`
plus a suffix (`output/run.h5` -> `output/run_spectrum.png`). Shared by the plot_*.py scripts of tools/."""


def save(fig, output, source, suffix):
    """Lays the figure out, writes it and prints the path (the scripts' only stdout)."""
    fig.tight_layout()
    out = output or (source[:-3] if source.endswith(".h5") else source) + suffix
    fig.savefig(out)
    print(out)
    return out
