#include "core/inbetween/inbetween_metrics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace chaoreo {

namespace {

void checkShapes(const GlobalMotion& a, const GlobalMotion& b) {
  if (a.frames != b.frames || a.joints != b.joints ||
      a.rotations.size() != b.rotations.size() || a.positions.size() != b.positions.size()) {
    throw std::invalid_argument("in-betweening metric: prediction and truth differ in shape");
  }
}

// Real part of the DFT of x, squared: numpy's np.square(np.real(np.fft.fft(x))).
void realPowerSpectrum(const std::vector<double>& x, std::vector<double>& power) {
  const std::size_t n = x.size();
  power.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double re = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
      // (k * t) mod n keeps the angle small, and so exact, for long sequences.
      const double angle = 2.0 * std::numbers::pi * static_cast<double>((k * t) % n) /
                           static_cast<double>(n);
      re += x[t] * std::cos(angle);
    }
    power[k] = re * re;
  }
}

}  // namespace

double sumOfFrameQuaternionErrors(const GlobalMotion& predicted, const GlobalMotion& truth) {
  checkShapes(predicted, truth);
  double sum = 0.0;
  for (int f = 0; f < truth.frames; ++f) {
    double squared = 0.0;
    for (int j = 0; j < truth.joints; ++j) {
      squared += (predicted.rotation(f, j).coeffs() - truth.rotation(f, j).coeffs()).squaredNorm();
    }
    sum += std::sqrt(squared);
  }
  return sum;
}

PositionStatistics positionStatistics(const std::vector<GlobalMotion>& training) {
  PositionStatistics stats;
  if (training.empty()) return stats;
  const int joints = training.front().joints;
  const std::size_t coordinates = static_cast<std::size_t>(joints) * 3;
  std::vector<double> sum(coordinates, 0.0);
  std::vector<double> sumOfSquares(coordinates, 0.0);
  long count = 0;
  for (const GlobalMotion& g : training) {
    if (g.joints != joints) {
      throw std::invalid_argument("positionStatistics: the training windows differ in joints");
    }
    for (int f = 0; f < g.frames; ++f, ++count) {
      for (int j = 0; j < joints; ++j) {
        for (int c = 0; c < 3; ++c) {
          const double v = g.position(f, j)[c];
          sum[j * 3 + c] += v;
          sumOfSquares[j * 3 + c] += v * v;
        }
      }
    }
  }
  stats.mean.resize(coordinates);
  stats.stddev.resize(coordinates);
  for (std::size_t i = 0; i < coordinates; ++i) {
    const double mean = count > 0 ? sum[i] / count : 0.0;
    const double variance = count > 0 ? std::max(0.0, sumOfSquares[i] / count - mean * mean) : 0.0;
    stats.mean[i] = mean;
    const double deviation = std::sqrt(variance);
    stats.stddev[i] = deviation < 1e-9 ? 1.0 : deviation;
  }
  return stats;
}

double sumOfFramePositionErrors(const GlobalMotion& predicted, const GlobalMotion& truth,
                                const PositionStatistics& statistics) {
  checkShapes(predicted, truth);
  if (statistics.stddev.size() != static_cast<std::size_t>(truth.joints) * 3) {
    throw std::invalid_argument("in-betweening metric: position statistics have the wrong size");
  }
  double sum = 0.0;
  for (int f = 0; f < truth.frames; ++f) {
    double squared = 0.0;
    for (int j = 0; j < truth.joints; ++j) {
      for (int c = 0; c < 3; ++c) {
        // The mean cancels in the difference of two z-scores; only the scale matters.
        const double d = (predicted.position(f, j)[c] - truth.position(f, j)[c]) /
                         statistics.stddev[j * 3 + c];
        squared += d * d;
      }
    }
    sum += std::sqrt(squared);
  }
  return sum;
}

void NpssAccumulator::add(const GlobalMotion& predicted, const GlobalMotion& truth) {
  checkShapes(predicted, truth);
  const int frames = truth.frames;
  std::vector<double> x(frames);
  std::vector<double> y(frames);
  std::vector<double> truthPower;
  std::vector<double> predictedPower;
  for (int j = 0; j < truth.joints; ++j) {
    for (int c = 0; c < 4; ++c) {
      for (int f = 0; f < frames; ++f) {
        x[f] = truth.rotation(f, j).coeffs()[c];
        y[f] = predicted.rotation(f, j).coeffs()[c];
      }
      realPowerSpectrum(x, truthPower);
      realPowerSpectrum(y, predictedPower);
      double truthTotal = 0.0;
      double predictedTotal = 0.0;
      for (int k = 0; k < frames; ++k) {
        truthTotal += truthPower[k];
        predictedTotal += predictedPower[k];
      }
      if (truthTotal <= 0.0) continue;  // weight 0: contributes nothing to the weighted mean
      double truthCdf = 0.0;
      double predictedCdf = 0.0;
      double emd = 0.0;
      for (int k = 0; k < frames; ++k) {
        truthCdf += truthPower[k] / truthTotal;
        // A prediction without power has no spectrum to compare: its cumulative stays 0.
        if (predictedTotal > 0.0) predictedCdf += predictedPower[k] / predictedTotal;
        emd += std::abs(predictedCdf - truthCdf);
      }
      weightedDistance_ += emd * truthTotal;
      totalWeight_ += truthTotal;
    }
  }
}

double NpssAccumulator::value() const {
  return totalWeight_ > 0.0 ? weightedDistance_ / totalWeight_ : 0.0;
}

void InbetweenScoreAccumulator::add(const GlobalMotion& predicted, const GlobalMotion& truth) {
  quaternionErrors_ += sumOfFrameQuaternionErrors(predicted, truth);
  positionErrors_ += sumOfFramePositionErrors(predicted, truth, statistics_);
  npss_.add(predicted, truth);
  frames_ += truth.frames;
  ++sequences_;
}

InbetweenScores InbetweenScoreAccumulator::scores() const {
  InbetweenScores s;
  if (frames_ > 0) {
    s.l2q = quaternionErrors_ / static_cast<double>(frames_);
    s.l2p = positionErrors_ / static_cast<double>(frames_);
  }
  s.npss = npss_.value();
  return s;
}

}  // namespace chaoreo
