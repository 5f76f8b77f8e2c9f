// The model dispatch, written once: the run-time selected normal, tangential and rolling
// models of constant/interactionProperties become one concrete ContactModel<N, T, R>, and
// f(model, table) runs with it and its parameter table (ContactModel::Table). std::visit over
// the three registry variants (modelRegistry.H) instantiates f for every combination; the
// pair loop inside f then carries no dispatch at all.
#pragma once

#include "contactModel.H"
#include "interactionProperties.H"

#include <variant>

namespace packFoam
{

template<class F>
decltype(auto) withContactModel(const InteractionProperties& ip, F&& f)
{
    return std::visit(
        [&](const auto& normal, const auto& tangential, const auto& rolling) -> decltype(auto) {
            using Model = ContactModel<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>,
                                       std::decay_t<decltype(rolling)>>;
            const Model model{normal, tangential, rolling};
            const typename Model::Table table = ip.contactTable<Model>();
            return f(model, table);
        },
        ip.normal(), ip.tangential(), ip.rolling());
}

} // namespace packFoam
