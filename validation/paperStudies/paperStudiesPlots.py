"""The figures of the paper's studies (paperStudies.py computes, this draws):
fig5_packingVsRatio.png, fig6_shellCoreVsRatio.png, fig7_packingVsSigma.png,
fig8_shellCoreVsSigma.png, fig10_packingVsForceRatio.png (and its peak
variant), packingVsGamma.png, packingHistory.png, runtime.png, in the
current folder. gs: the granules (paperStudies.granule), fit / fitPeak: the
fig. 10 fits (a, b, R^2) or None, core_min: the porous-core threshold."""
import math


def plots(gs, omegaOs, ratios, sfs, fit, fitPeak, core_min):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = ["-o", "--s", ":^", "-.v", "-D"]
    markers = ["o", "s", "^", "v", "D"]
    by = lambda wo, sf: sorted((g for g in gs if abs(g["omegaO"] - wo) < 1 and abs(g["sigmaFactor"] - sf) < 1e-3),
                               key=lambda g: g["ratio"])
    size = gs[0]["size"]

    # fig. 5
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for i, wo in enumerate(omegaOs):
        gg = by(wo, 1.0)
        if gg:
            ax.plot([g["ratio"] for g in gg], [g["packing"] for g in gg], styles[i % 5], color="k",
                    label=r"$\omega_o$ = %g kN/m$^2$" % (wo / 1e3))
            ax.plot([g["ratio"] for g in gg], [g["packingPeak"] for g in gg], styles[i % 5], color="0.7", lw=0.8)
    ax.plot([], [], "-", color="0.7", label="peak while drying")
    ax.set_xlabel(r"$\omega_i/\omega_o$"); ax.set_ylabel("packing density (dry granule)")
    ax.set_title(r"fig. 5: $\sigma = \sigma_0$ (%s granule)" % size, fontsize=10)
    ax.legend(fontsize=8); ax.grid(alpha=0.3); fig.tight_layout(); fig.savefig("fig5_packingVsRatio.png", dpi=120)
    plt.close(fig)

    # figs. 6 and 8: core (green) and dense shell (blue) extents
    def shell_core(groups, xkey, xlabel, fname, title, logx=False):
        fig, axs = plt.subplots(1, len(groups), figsize=(3.2 * len(groups), 3.4), sharey=True, squeeze=False)
        for ax, (label, gg) in zip(axs[0], groups):
            xs = list(range(len(gg)))
            core = [1e6 * g["coreRadius"] for g in gg]
            outer = [1e6 * g["outerRadius"] for g in gg]
            ax.bar(xs, core, color="tab:green", label="porous core")
            ax.bar(xs, [o - c for o, c in zip(outer, core)], bottom=core, color="tab:blue", label="dense shell")
            ax.set_xticks(xs)
            ax.set_xticklabels(["%.3g" % g[xkey] for g in gg], fontsize=8)
            ax.set_title(label, fontsize=9); ax.set_xlabel(xlabel)
        axs[0][0].set_ylabel(r"radius [$\mu$m]"); axs[0][0].legend(fontsize=7)
        fig.suptitle(title, fontsize=10); fig.tight_layout(); fig.savefig(fname, dpi=120); plt.close(fig)

    shell_core([(r"$\omega_o$ = %g kN/m$^2$" % (wo / 1e3), by(wo, 1.0)) for wo in omegaOs if by(wo, 1.0)],
               "ratio", r"$\omega_i/\omega_o$", "fig6_shellCoreVsRatio.png",
               r"fig. 6: $\sigma = \sigma_0$ (%s granule)" % size)
    bysig = lambda r: sorted((g for g in gs if abs(g["omegaO"] - 150e3) < 1 and abs(g["ratio"] - r) < 1e-9),
                             key=lambda g: g["sigmaFactor"])
    if len(sfs) > 1:
        shell_core([(r"$\omega_i/\omega_o$ = %g" % r, bysig(r)) for r in ratios if bysig(r)],
                   "sigmaFactor", r"$\sigma/\sigma_0$", "fig8_shellCoreVsSigma.png",
                   r"fig. 8: $\omega_o$ = 150 kN/m$^2$ (%s granule)" % size)

        # fig. 7
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for i, r in enumerate(ratios):
            gg = bysig(r)
            ax.semilogx([g["sigma"] * 1e3 for g in gg], [g["packing"] for g in gg], styles[i % 5], color="k",
                        label=r"$\omega_i/\omega_o$ = %g" % r)
            ax.semilogx([g["sigma"] * 1e3 for g in gg], [g["packingPeak"] for g in gg], styles[i % 5],
                        color="0.7", lw=0.8)
        ax.plot([], [], "-", color="0.7", label="peak while drying")
        ax.set_xlabel(r"$\sigma$ [mN/m]"); ax.set_ylabel("packing density (dry granule)")
        ax.set_title(r"fig. 7: $\omega_o$ = 150 kN/m$^2$ (%s granule)" % size, fontsize=10)
        ax.legend(fontsize=8); ax.grid(alpha=0.3, which="both"); fig.tight_layout()
        fig.savefig("fig7_packingVsSigma.png", dpi=120); plt.close(fig)

    # fig. 10: x = 0 (omega_i = 0) cannot go on the log axis: a strip at the left
    def fig10(fit, key, xk, fname, what):
        a, b, r2 = fit
        fig, (ax0, ax) = plt.subplots(1, 2, figsize=(6.5, 4), sharey=True,
                                      gridspec_kw={"width_ratios": [1, 6], "wspace": 0.05})
        cmap = plt.get_cmap("viridis")
        col = lambda wo: cmap((wo - min(omegaOs)) / max(max(omegaOs) - min(omegaOs), 1))
        pos = [g for g in gs if g[xk] > 0]
        zero = [g for g in gs if g[xk] <= 0]
        for wo in omegaOs:
            p = [g for g in pos if abs(g["omegaO"] - wo) < 1]
            ax.semilogx([g[xk] for g in p], [g[key] for g in p], "o", color=col(wo),
                        label=r"$\omega_o$ = %g kN/m$^2$" % (wo / 1e3))
            z = [g for g in zero if abs(g["omegaO"] - wo) < 1]
            ax0.plot([0] * len(z), [g[key] for g in z], "o", color=col(wo))
        xs = sorted(g[xk] for g in pos)
        xx = [xs[0] * (xs[-1] / xs[0]) ** (k / 50) for k in range(51)]
        ax.semilogx(xx, [a * math.log(x) + b for x in xx], "k--",
                    label=r"$f = %.3g\,\ln x + %.3g$, $R^2$ = %.2f" % (a, b, r2))
        ax0.set_xticks([0]); ax0.set_xticklabels([r"$\omega_i$=0"], fontsize=8); ax0.set_xlim(-1, 1)
        ax0.set_ylabel("packing density (%s)" % what)
        ax.set_xlabel(r"$\omega_i\,l/\sigma$ ($l$ = granule diameter)")
        ax.legend(fontsize=7); ax.grid(alpha=0.3, which="both")
        ax.set_title("fig. 10 (%s granule; fit on the %d with $\\omega_i > 0$)" % (size, len(pos)), fontsize=9)
        fig.savefig(fname, dpi=120, bbox_inches="tight"); plt.close(fig)

    if fit:
        fig10(fit, "packing", "x", "fig10_packingVsForceRatio.png", "dry granule")
    if fitPeak:
        fig10(fitPeak, "packingPeak", "xPeak", "fig10peak_packingVsForceRatio.png", "peak while drying")

    # packing density and porous core against Gamma (omega_i = 0: a strip)
    if len(sfs) > 1:
        fig, axs = plt.subplots(2, 2, figsize=(7, 6), sharey="row", sharex="col",
                                gridspec_kw={"width_ratios": [1, 6], "wspace": 0.05})
        cmap = plt.get_cmap("plasma")
        lsf = [math.log10(sf) for sf in sfs]
        col = lambda sf: cmap(0.85 * (math.log10(sf) - min(lsf)) / max(max(lsf) - min(lsf), 1e-12))
        for row, (key, label) in enumerate((("packing", "packing density (dry granule)"),
                                            ("coreOverOuter", "core radius / outer radius"))):
            for g in gs:
                v = g[key]
                m = markers[omegaOs.index(g["omegaO"]) % 5]
                if g["Gamma"] > 0:
                    axs[row][1].semilogx([g["Gamma"]], [v], m, color=col(g["sigmaFactor"]))
                else:
                    axs[row][0].plot([0], [v], m, color=col(g["sigmaFactor"]))
            axs[row][0].set_ylabel(label)
            axs[row][1].grid(alpha=0.3, which="both")
        axs[1][1].axhline(core_min, color="0.5", ls=":", lw=0.8)
        for sf in sfs:
            axs[0][1].plot([], [], "o", color=col(sf), label=r"$\sigma/\sigma_0$ = %.3g" % sf)
        for i, wo in enumerate(omegaOs):
            axs[0][1].plot([], [], markers[i % 5], color="k", mfc="none", label=r"$\omega_o$ = %g kN/m$^2$" % (wo / 1e3))
        axs[0][1].legend(fontsize=6, ncol=2)
        axs[1][0].set_xticks([0]); axs[1][0].set_xticklabels([r"$\omega_i$=0"], fontsize=8)
        axs[1][0].set_xlim(-1, 1)
        axs[1][1].set_xlabel(r"$\Gamma$: wet bond pull-off / largest capillary pull (present area)")
        fig.suptitle("the regime's wet bond group (%s granule)" % size, fontsize=10)
        fig.savefig("packingVsGamma.png", dpi=120, bbox_inches="tight"); plt.close(fig)

    # packing density while drying, against t/t_end
    fig, ax = plt.subplots(figsize=(5.5, 4))
    lines = ["-", "--", ":", "-."]
    for g in gs:
        h = g["history"]
        if h and abs(g["sigmaFactor"] - 1) < 1e-3:
            ax.plot([r[0] / g["tEnd"] for r in h], [r[1] for r in h], lw=1,
                    ls=lines[omegaOs.index(g["omegaO"]) % 4], color="C%d" % ratios.index(g["ratio"]),
                    label=r"$\omega_o$ %g, $\omega_i/\omega_o$ %g" % (g["omegaO"] / 1e3, g["ratio"]))
    ax.set_xlabel("t / t_dry"); ax.set_ylabel("packing density (hull)")
    ax.set_title(r"while drying, $\sigma = \sigma_0$ (%s granule)" % size, fontsize=10)
    ax.legend(fontsize=6, ncol=2); ax.grid(alpha=0.3); fig.tight_layout(); fig.savefig("packingHistory.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for i, r in enumerate(ratios):
        gg = [g for g in gs if abs(g["ratio"] - r) < 1e-9]
        ax.semilogx([g["sigmaFactor"] for g in gg], [g["runtime"] for g in gg], markers[i % 5],
                    label=r"$\omega_i/\omega_o$ = %g" % r)
    ax.set_xlabel(r"$\sigma/\sigma_0$"); ax.set_ylabel("wall-clock run time [s]")
    ax.set_title("run time per granule (%s, 2 at a time, shared cores)" % size, fontsize=9)
    ax.legend(fontsize=8); ax.grid(alpha=0.3, which="both"); fig.tight_layout(); fig.savefig("runtime.png", dpi=120)
    plt.close(fig)
