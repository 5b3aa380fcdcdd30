#pragma once
// Discrete Fourier transform of a real sequence, O(N log N) for every length N:
//   X_k = sum_{n=0}^{N-1} x_n exp(-i 2 pi k n / N),  k = 0 .. N/2 (the one-sided spectrum; X_{N-k} = conj X_k).
// When N = 2^a 3^b 5^c it is Eigen's FFT (unsupported/Eigen/FFT, kissfft back end, whose radix 2, 3, 4 and 5 stages
// are O(N log N)). Any other N would need kissfft's generic butterfly, O(p) per sample for each prime factor p (O(N^2)
// for a prime N), so the exact-length transform is done by Bluestein's chirp-z identity instead,
//   k n = (k^2 + n^2 - (k - n)^2) / 2  =>  X_k = w_k sum_n (x_n w_n) conj(w_{k-n}),  w_m = exp(-i pi m^2 / N),
// a convolution computed with Eigen's FFT of a power-of-two length M >= 2N - 1. The chirp angle is reduced
// exactly (m^2 mod 2N in integers) so it stays accurate for long records. No padding of the record: the bins are
// those of length N.
#include <complex>
#include <cstddef>
#include <vector>

namespace marops::math {

// X_0 .. X_{N/2} of x (a single X_0 = 0 for an empty x).
std::vector<std::complex<double>> real_dft(const std::vector<double>& x);

// True when n > 0 has no prime factor other than 2, 3 and 5 (Eigen's FFT is used directly).
bool is_five_smooth(std::size_t n);

}  // namespace marops::math
