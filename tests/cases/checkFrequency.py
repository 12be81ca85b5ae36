"""Dominant frequency of one gauge after t0 = N periods, against the flap's (1 %).
Hann window and a fine zero-padded FFT: the peak is resolved to far better than 1 %."""
import sys
import numpy as np

table, period, periodsSkipped, column = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
data = np.loadtxt(table, comments="#")
t, eta = data[:, 0], data[:, column]
keep = t >= periodsSkipped * period
t, eta = t[keep], eta[keep]
if len(t) < 50 or np.isnan(eta).any():
    sys.exit(f"FAIL: {len(t)} samples after {periodsSkipped} periods, NaN: {np.isnan(eta).any()}")
dt = np.median(np.diff(t))
u = np.interp(np.arange(t[0], t[-1], dt), t, eta)
u = (u - u.mean()) * np.hanning(len(u))
spectrum = np.abs(np.fft.rfft(u, 64 * len(u)))
f = np.fft.rfftfreq(64 * len(u), dt)
fPeak, fFlap = f[spectrum.argmax()], 1 / period
amp = eta.std() * np.sqrt(2)
print(f"gauge frequency {fPeak:.4f} Hz, flap {fFlap:.4f} Hz ({100 * (fPeak / fFlap - 1):+.2f} %), amplitude ~{amp:.4f} m")
if amp < 1e-3:
    sys.exit("FAIL: no wave at the gauge")
if abs(fPeak / fFlap - 1) > 0.01:
    sys.exit("FAIL: frequency off by more than 1 %")
print("OK")
