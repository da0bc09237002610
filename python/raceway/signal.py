"""Signal analysis on numpy arrays: the code of `raceway analyze` (docs/analysis.md).

Every function takes the samples `x` (1-D, float) and the sample rate `fs` ("20 kHz" or Hz) and
returns a dict-like Record with numpy arrays: frequency [Hz] and value (the amplitude in the
unit of x, or the density in unit²/Hz).
"""

def _native():
    from . import _native as native  # noqa: PLC0415  (the package's own check)
    return native()


def spectrum(x, fs, window=None):
    """Amplitude spectrum of the whole record (one FFT; window "flattop" by default, so line
    amplitudes read within 0.02 %; "hann" or "rectangular" otherwise)."""
    from . import Record  # noqa: PLC0415
    return Record(_native().spectrum(x, fs, window))


def psd(x, fs, window=None, segment=0, overlap=0.5):
    """Welch power spectral density [unit²/Hz]: segments of `segment` samples (0 = min(N,
    4096)), overlapping by `overlap`, Hann window by default."""
    from . import Record  # noqa: PLC0415
    return Record(_native().psd(x, fs, window, int(segment), float(overlap)))


def envelope(x, fs, band=None, squared=False, window=None):
    """Envelope spectrum in `band` = (low, high) (default: the fast kurtogram's band); the
    Record also gives the band used, band_automatic and spectral_kurtosis."""
    from . import Record  # noqa: PLC0415
    return Record(_native().envelope(x, fs, band, bool(squared), window))


def statistics(x):
    """mean, rms, standard deviation, peak, crest factor, skewness, kurtosis, ... of x (the
    statistics block of `raceway analyze --json`)."""
    from . import Record  # noqa: PLC0415
    return Record(_native().statistics(x))
