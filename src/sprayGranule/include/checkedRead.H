/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Checked dictionary look-ups for model coefficients. Every failure is a
    FatalIOError that names the keyword, the dictionary (with its file) and
    the rule that was broken, so a user knows what to fix. NaN and inf fail
    every range check (all comparisons with NaN are false); v1912 reads
    "nan" and "inf" as words, which the scalar readers refuse as "not a
    number" with the keyword (get<scalar>'s own error names only the
    stream). Whole numbers (readLabelInRangeOrDefault) refuse 2.5 instead
    of truncating it, switches (readBoolOrDefault) refuse -1 and 2, which
    v1912 takes as true, and enumerations (readEnumOrDefault) name the
    keyword, which Enum::getOrDefault does not.
    validation/badInput fuzzes every keyword read through these.

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleCheckedRead_H
#define sprayGranuleCheckedRead_H

#include "dictionary.H"
#include "error.H"
#include "Enum.H"
#include "Switch.H"
#include <cmath>

namespace Foam
{
namespace sprayGranule
{

//- The first token of a primitive entry, or nullptr (no entry, a
//  dictionary, no token)
inline const token* firstToken(const entry* ePtr)
{
    return
        ePtr && !ePtr->isDict() && ePtr->stream().size()
      ? &ePtr->stream()[0]
      : nullptr;
}

//- ": found <token>" for a message, if the entry has a token
inline OSstream& writeFound(OSstream& os, const entry* ePtr)
{
    const token* t = firstToken(ePtr);
    if (t)
    {
        os  << ": found " << t->info();
    }
    return os;
}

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
    if (!dict.found(keyword, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing mandatory entry '" << keyword << "' in dictionary "
            << dict.name() << nl << "    Required: " << rule << nl
            << exit(FatalIOError);
    }
    // v1912 reads "nan" and "inf" as words: refuse every non-number here
    // with the keyword, not as the stream error of get<scalar>
    const entry* ePtr = dict.findEntry(keyword, keyType::LITERAL);
    const token* t = firstToken(ePtr);
    if (!t || !t->isNumber())
    {
        OSstream& os = FatalIOErrorInFunction(dict);
        os  << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " is not a number";
        writeFound(os, ePtr)
            << nl << "    Required: " << rule << nl << exit(FatalIOError);
    }
    const scalar v = dict.get<scalar>(keyword);
    const bool ok =
        std::isfinite(v)
     && (loInclusive ? v >= lo : v > lo)
     && (hiInclusive ? v <= hi : v < hi);
    if (!ok)
    {
        OSstream& os = FatalIOErrorInFunction(dict);
        os  << "Entry '" << keyword << "' = " << v << " in dictionary "
            << dict.name() << " is out of range." << nl
            << "    Required: " << rule;
        if (hi >= GREAT)
        {
            // The bound of the 'no upper limit' readers
            os  << " (and at most " << hi << ")";
        }
        os  << nl << exit(FatalIOError);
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
    if (!dict.found(keyword, keyType::LITERAL))
    {
        return deflt;
    }
    return readScalarInRange(dict, keyword, lo, loInclusive, hi, hiInclusive, rule);
}

//- Optional whole number with a default, checked like
//  readScalarInRangeOrDefault (inclusive bounds); 2.5 is refused, not
//  truncated
inline label readLabelInRangeOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const label deflt,
    const label lo,
    const label hi,
    const char* rule
)
{
    const scalar v = readScalarInRangeOrDefault
    (
        dict, keyword, deflt, lo, true, hi, true, rule
    );
    if (v != std::round(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' = " << v << " in dictionary "
            << dict.name() << " is not a whole number." << nl
            << "    Required: " << rule << nl << exit(FatalIOError);
    }
    return label(v);
}


//- Optional switch with a default: true/false, on/off, yes/no, 0/1. v1912
//  takes any number as a bool (-1 is true); this refuses all but 0 and 1.
inline bool readBoolOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const bool deflt
)
{
    const entry* ePtr = dict.findEntry(keyword, keyType::LITERAL);
    if (!ePtr)
    {
        return deflt;
    }
    const token* t = firstToken(ePtr);
    if (t && ePtr->stream().size() == 1)
    {
        if (t->isLabel() && (t->labelToken() == 0 || t->labelToken() == 1))
        {
            return t->labelToken() == 1;
        }
        if (t->isWord())
        {
            const Switch sw(t->wordToken(), true);
            if (sw.valid())
            {
                return bool(sw);
            }
        }
    }
    OSstream& os = FatalIOErrorInFunction(dict);
    os  << "Entry '" << keyword << "' in dictionary " << dict.name()
        << " is not a switch (true/false, on/off, yes/no, 0/1)";
    writeFound(os, ePtr) << nl << exit(FatalIOError);
    return deflt;
}


//- The single word (or string) an entry holds; empty otherwise
inline word entryWord(const entry* ePtr)
{
    const token* t = firstToken(ePtr);
    if (t && ePtr->stream().size() == 1)
    {
        if (t->isWord())
        {
            return t->wordToken();
        }
        if (t->isString())
        {
            return word(t->stringToken());
        }
    }
    return word::null;
}


//- Optional choice among a few words with a default; an entry that is not
//  one of them is a FatalIOError naming the keyword, the file and the list
inline word readChoiceOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const wordList& choices,
    const word& deflt
)
{
    const entry* ePtr = dict.findEntry(keyword, keyType::LITERAL);
    if (!ePtr)
    {
        return deflt;
    }
    const word w(entryWord(ePtr));
    if (w.empty() || !choices.found(w))
    {
        OSstream& os = FatalIOErrorInFunction(dict);
        os  << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " is not one of " << choices;
        writeFound(os, ePtr) << nl << exit(FatalIOError);
    }
    return w;
}


//- Optional enumeration with a default. v1912's Enum::getOrDefault says
//  "x is not in enumeration" without the keyword; this names it.
template<class EnumType>
inline EnumType readEnumOrDefault
(
    const Enum<EnumType>& names,
    const dictionary& dict,
    const word& keyword,
    const EnumType deflt
)
{
    const entry* ePtr = dict.findEntry(keyword, keyType::LITERAL);
    if (!ePtr)
    {
        return deflt;
    }
    const word w(entryWord(ePtr));
    if (w.empty() || !names.found(w))
    {
        OSstream& os = FatalIOErrorInFunction(dict);
        os  << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " is not one of " << names.sortedToc();
        writeFound(os, ePtr) << nl << exit(FatalIOError);
    }
    return names[w];
}


} // End namespace sprayGranule
} // End namespace Foam

#endif
