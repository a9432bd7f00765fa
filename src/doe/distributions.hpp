// Probability distributions needed by the ANOVA: the regularized incomplete
// beta function and the upper tail of Fisher's F distribution.
#pragma once

namespace clod::doe {

// Regularized incomplete beta function
//   I_x(a, b) = B(x; a, b) / B(a, b),  B(x; a, b) = int_0^x t^(a-1) (1-t)^(b-1) dt,
// for a > 0, b > 0, 0 <= x <= 1. Evaluated with the continued fraction
//   I_x(a,b) = x^a (1-x)^b / (a B(a,b)) * 1/(1+ d1/(1+ d2/(1+ ...)))
//   d_(2m+1) = -(a+m)(a+b+m) x / ((a+2m)(a+2m+1)),
//   d_(2m)   =  m (b-m) x / ((a+2m-1)(a+2m)),
// (modified Lentz algorithm), using the symmetry I_x(a,b) = 1 - I_(1-x)(b,a)
// for x > (a+1)/(a+b+2) where the fraction converges slowly. The absolute
// error is below 1e-13 for the parameter ranges of designed experiments
// (a, b up to a few thousand). Throws clod::doe::Error on invalid arguments.
double regularized_incomplete_beta(double a, double b, double x);

// Upper tail of the F distribution with (d1, d2) degrees of freedom:
//   P(F > f) = I_(d2 / (d2 + d1 f))(d2 / 2, d1 / 2),
// which is the p-value of an ANOVA F test. Returns 1 for f <= 0.
double f_upper_tail(double f, double d1, double d2);

// Two-sided p-value of Student's t with nu degrees of freedom:
//   P(|T| > |t|) = I_(nu / (nu + t^2))(nu / 2, 1 / 2).
double t_two_sided(double t, double nu);

}  // namespace clod::doe
