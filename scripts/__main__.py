"""``python -m scripts``: list the post-processing commands."""

TOOLS = {
    "profiles": "dumps -> eq. (3) profiles (alpha, depth, u, Fr) as CSV + PNG (Figs. 3, 5)",
    "plots": "overlay several profile CSVs (e.g. dry vs. wet, Fig. 5)",
    "compare": "run profiles vs. reference CSV: L1/L2/max norms + overlay PNGs",
    "theory": "1-D shallow-flow theory of a contraction: regime, jump position, reference CSV",
    "bridging": "jam (arch) detection at an opening: time, discharged mass, arch particles",
}

if __name__ == "__main__":
    print("post-processing commands (python -m scripts.<name> --help):")
    for k, v in TOOLS.items():
        print(f"  {k:<9s} {v}")
