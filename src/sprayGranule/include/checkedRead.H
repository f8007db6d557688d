/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Checked dictionary look-ups for model coefficients. Every failure is a
    FatalIOError that names the keyword, the dictionary (with its file) and
    the rule that was broken, so a user knows what to fix. NaN and inf fail
    every range check (all comparisons with NaN are false).

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleCheckedRead_H
#define sprayGranuleCheckedRead_H

#include "dictionary.H"
#include "error.H"
#include <cmath>

namespace Foam
{
namespace sprayGranule
{

//- Read a mandatory scalar and check lo < value (or lo <= value) and
//  value < hi (or <= hi). 'rule' is the human statement of the range.
inline scalar readScalarInRange
(
    const dictionary& dict,
    const word& keyword,
    const scalar lo,
    const bool loInclusive,
    const scalar hi,
    const bool hiInclusive,
    const char* rule
)
{
    if (!dict.found(keyword))
    {
        FatalIOErrorInFunction(dict)
            << "Missing mandatory entry '" << keyword << "' in dictionary "
            << dict.name() << nl << "    Required: " << rule << nl
            << exit(FatalIOError);
    }
    const scalar v = dict.get<scalar>(keyword);
    const bool ok =
        std::isfinite(v)
     && (loInclusive ? v >= lo : v > lo)
     && (hiInclusive ? v <= hi : v < hi);
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' = " << v << " in dictionary "
            << dict.name() << " is out of range." << nl
            << "    Required: " << rule << nl
            << exit(FatalIOError);
    }
    return v;
}

//- Mandatory strictly positive scalar
inline scalar readPositive(const dictionary& dict, const word& keyword)
{
    return readScalarInRange
    (
        dict, keyword, 0, false, GREAT, true,
        (keyword + " > 0").c_str()
    );
}

//- Mandatory non-negative scalar
inline scalar readNonNegative(const dictionary& dict, const word& keyword)
{
    return readScalarInRange
    (
        dict, keyword, 0, true, GREAT, true,
        (keyword + " >= 0").c_str()
    );
}

//- Optional scalar with a default; checked like readScalarInRange if given
inline scalar readScalarInRangeOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const scalar lo,
    const bool loInclusive,
    const scalar hi,
    const bool hiInclusive,
    const char* rule
)
{
    if (!dict.found(keyword))
    {
        return deflt;
    }
    return readScalarInRange(dict, keyword, lo, loInclusive, hi, hiInclusive, rule);
}

} // End namespace sprayGranule
} // End namespace Foam

#endif
