// One scalar parameter of a species pair or species-wall contact (subModel.H's ContactPair):
// the pair's entry of `pairs` if it sets `key`, else the model's default. check(value, dict)
// refuses a bad value in the dictionary it was read from (a default was checked when read).
#pragma once

#include "dictionary.H"
#include "subModel.H"

namespace packFoam
{

template<class Check>
scalar pairParameter(const ContactPair& p, const char* key, scalar deflt, Check&& check)
{
    if (!p.override || !p.override->found(key)) return deflt;
    const scalar value = p.override->get<scalar>(key);
    check(value, *p.override);
    return value;
}

} // namespace packFoam
