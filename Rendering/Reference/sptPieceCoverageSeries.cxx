#include "sptPieceCoverageSeries.h"

#include "sptDisjointRayIntegral.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
namespace
{
constexpr int MaximumDepthTerms = 12;
constexpr int MaximumTaylorDegree = 12;

// Gauss-Legendre, 4 points on [-1, 1] (as PieceCoverageByGauss).
constexpr double GaussNodes[2] = { 0.339981043584856264802665759103244687,
  0.861136311594052575223946488892809505 };
constexpr double GaussWeights[2] = { 0.652145154862546142626936050778000593,
  0.347854845137453857373063949221999407 };

/// tau(v) = sum_j Coefficients[j] v^j, v = x / L - 1/2, j <= Degree.
struct DepthPolynomial
{
  int Degree = 1;
  double Coefficients[MaximumDepthTerms + 2] = {};

  double operator()(double v) const
  {
    double sum = this->Coefficients[this->Degree];
    for (int j = this->Degree - 1; j >= 0; --j)
    {
      sum = sum * v + this->Coefficients[j];
    }
    return sum;
  }
};

/// r = da / (1 - a_m) (signed) and lambda = L / u of piece.
void Ratios(const LinearPiece& piece, double& r, double& lambda)
{
  const double middle = 0.5 * (piece.Opacity0 + piece.Opacity1);
  r = (piece.Opacity1 - piece.Opacity0) / (1.0 - middle);
  lambda = piece.Length * piece.InverseUnitDistance;
}

/// The series of tau(v) truncated after r^terms, its constant g such that
/// tau(1/2) is the exact depth tau.
DepthPolynomial BuildDepthPolynomial(double r, double lambda, double tau, int terms)
{
  // c_k = r^k / (k (k+1)); tau(1/2) / lambda = g + sum over even k of c_k / 2^k;
  // tau(0) / lambda = g / 2 - sum_k c_k (-1/2)^(k+1).
  DepthPolynomial polynomial;
  polynomial.Degree = terms + 1;
  double rPower = 1.0, half = -0.5; // r^k, (-1/2)^(k+1)
  double evenSum = 0.0, middleSum = 0.0;
  for (int k = 1; k <= terms; ++k)
  {
    rPower *= r;
    half *= -0.5;
    const double c = rPower / (double(k) * (k + 1));
    polynomial.Coefficients[k + 1] = lambda * c;
    middleSum += c * half;
    if (k % 2 == 0)
    {
      evenSum -= 2.0 * c * half; // c / 2^k, as (-1/2)^(k+1) = -1 / 2^(k+1) for even k
    }
  }
  const double g = tau / lambda - evenSum;
  polynomial.Coefficients[0] = lambda * (0.5 * g - middleSum);
  polynomial.Coefficients[1] = lambda * g;
  return polynomial;
}

/// 2 lambda q^(K+1) / ((K+1) (K+2) (1 - q)), given q^(K+1).
double DepthTailBound(double lambda, double q, double qPower, int terms)
{
  if (q == 0.0)
  {
    return 0.0;
  }
  return 2.0 * lambda * qPower / ((terms + 1.0) * (terms + 2.0) * (1.0 - q));
}
}

//------------------------------------------------------------------------------
double PieceDepthSeriesBound(const LinearPiece& piece, int terms)
{
  double r, lambda;
  Ratios(piece, r, lambda);
  const double q = 0.5 * std::abs(r);
  if (!(q < 1.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  return DepthTailBound(lambda, q, std::pow(q, terms + 1), terms);
}

//------------------------------------------------------------------------------
double PieceDepthBySeries(const LinearPiece& piece, double tau, int terms, double x)
{
  double r, lambda;
  Ratios(piece, r, lambda);
  terms = std::min(std::max(terms, 0), MaximumDepthTerms);
  return BuildDepthPolynomial(r, lambda, tau, terms)(x / piece.Length - 0.5);
}

//------------------------------------------------------------------------------
bool PieceCoverageBySeries(const LinearPiece& piece, double tau, double gaussBound,
  double tolerance, double& coverage, PieceSeriesOrders* orders)
{
  // The error of J is at most the rule's (gaussBound) plus L times the
  // largest error of a node's value (the weights are positive and sum to L).
  // A node's value 1 - exp(-tau') with |tau' - tau| <= E (the depth series'
  // tail, PieceDepthSeriesBound) is off by at most E exp(E); the Taylor
  // polynomial of degree N of 1 - exp(-t) at t in [-E, T], T = tau + E, is
  // off by T^(N+1) / (N+1)! exp(E) (Lagrange's remainder: exp(-xi) <= exp(E)
  // for xi >= -E; tau(x) grows with x, so every node's depth is at most T).
  // With E <= 0.01, exp(E) < 1.02. Each truncation gets half of what the
  // rule's bound and a rounding allowance of 1e-15 L (node values below 2,
  // each a few ulps off) leave of the tolerance.
  const double length = piece.Length;
  double r, lambda;
  Ratios(piece, r, lambda);
  const double q = 0.5 * std::abs(r);
  if (!(lambda > 0.0) || !(tau >= 0.0) || !(q < 1.0) || !(gaussBound <= tolerance))
  {
    return false;
  }
  const double share = 0.5 * (tolerance - gaussBound - 1e-15 * length);
  if (!(share > 0.0))
  {
    return false;
  }
  int terms = 0;
  double qPower = q, depthError = 0.0;
  for (;; ++terms, qPower *= q)
  {
    depthError = DepthTailBound(lambda, q, qPower, terms);
    if (depthError <= 0.01 && 1.02 * length * depthError <= share)
    {
      break;
    }
    if (terms == MaximumDepthTerms)
    {
      return false;
    }
  }
  const double top = tau + depthError;
  if (!(top <= 2.0))
  {
    return false;
  }
  int degree = 1;
  double remainder = 0.5 * top * top; // T^(N+1) / (N+1)!
  while (1.02 * length * remainder > share)
  {
    if (degree == MaximumTaylorDegree)
    {
      return false;
    }
    ++degree;
    remainder *= top / (degree + 1);
  }
  static const double inverses[MaximumTaylorDegree + 1] = { 0.0, 1.0, 1.0 / 2, 1.0 / 3, 1.0 / 4,
    1.0 / 5, 1.0 / 6, 1.0 / 7, 1.0 / 8, 1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12 };
  // 1 - exp(-t) = t (1 - t/2 (1 - t/3 (... (1 - t/N)))).
  auto covered = [degree](double t) {
    double sum = 1.0;
    for (int n = degree; n >= 2; --n)
    {
      sum = 1.0 - t * inverses[n] * sum;
    }
    return t * sum;
  };
  const DepthPolynomial depth = BuildDepthPolynomial(r, lambda, tau, terms);
  double sum = 0.0;
  for (int i = 0; i < 2; ++i)
  {
    const double v = 0.5 * GaussNodes[i];
    sum += GaussWeights[i] * (covered(depth(-v)) + covered(depth(v)));
  }
  coverage = 0.5 * length * sum;
  if (orders)
  {
    orders->DepthTerms = terms;
    orders->TaylorDegree = degree;
  }
  return true;
}
}
