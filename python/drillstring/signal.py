"""Signal tools, written once: unit conversions, spectra and their peaks, the stick-slip index,
running means."""

import numpy as np

RPM = 30.0 / np.pi  # rpm per rad/s
KN = 1e-3  # kN per N
MM = 1e3  # mm per m
M_PER_H = 3600.0  # m/h per m/s


def rad_s(rpm):
    """A speed in rpm as rad/s (the FMU's unit)."""
    return rpm * np.pi / 30.0


def spectrum(t, x, skip=0.0):
    """Single-sided amplitude spectrum with a Hann window (a sine of amplitude A reads A) of the
    samples with t >= skip: (frequencies in Hz, amplitudes in x's unit)."""
    t, x = np.asarray(t), np.asarray(x)
    keep = t >= skip
    t, x = t[keep], x[keep] - x[keep].mean()
    amp = 2.0 * np.abs(np.fft.rfft(x * np.hanning(len(x)))) / (0.5 * len(x))
    return np.fft.rfftfreq(len(x), t[1] - t[0]), amp


def peak(f, a, lo=0.02, hi=30.0):
    """The largest amplitude within [lo, hi] Hz and its frequency."""
    band = (f >= lo) & (f <= hi)
    i = np.argmax(np.where(band, a, -1.0))
    return a[i], f[i]


def half_peak_to_peak(t, x, skip=0.0):
    x = np.asarray(x)[np.asarray(t) >= skip]
    return 0.5 * (x.max() - x.min())


def stick_slip_index(t, w, window):
    """(max − min)/(2 mean) of w over the last `window` seconds of t: the FMU's definition, for
    a signal the FMU does not see (e.g. a running mean of its bit speed); NaN if t spans less
    than the window (a running mean of a run shorter than its width has no samples)."""
    if len(t) == 0 or t[-1] - t[0] < window - 1e-9:
        return float("nan")
    m = t >= t[-1] - window + 1e-9
    return (w[m].max() - w[m].min()) / (2.0 * w[m].mean())


def running_mean(t, w, width=1.0):
    """The mean of w over the `width` seconds up to each sample, from the first full width on:
    (t, mean)."""
    n = int(round(width / (t[1] - t[0])))
    c = np.concatenate([[0.0], np.cumsum(w)])
    return t[n - 1 :], (c[n:] - c[:-n]) / n
