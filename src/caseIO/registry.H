#pragma once
// One registry for every model family chosen by name in a dictionary (kernels, wall
// treatments, time integrators, density diffusion, viscosity, shifting, wavemakers,
// wave models, stages, function objects): name -> factory.
//
//   const Registry<KernelChoice(double)>& kernels();      // the family's one function
//   kernels().make("wendlandC2", h);
//   kernels().select(dict, "kernel", "wendlandC2", h);    // reads the word, checks it
//
// An unknown name stops with the file, the line, the keyword, the valid choices and the
// nearest one ("did you mean"). A family is a function-local static built by a plain
// list of add() calls in one .C file: nothing is registered by static initialisers, so a
// static library cannot drop a model silently. Adding a model is one new file and one
// add() line.
//
// Product is what a factory returns: a value (a variant of compile-time policies, which
// the solver dispatches once with std::visit) or a std::unique_ptr to a base class.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dictionary.H"
#include "error.H"

namespace swf {

template<class Signature> class Registry;

template<class Product, class... Args>
class Registry<Product(Args...)>
{
public:
    using Factory = std::function<Product(Args...)>;

    // `family` names the choice in messages ("kernel", "wallTreatment type").
    explicit Registry(std::string family) : family_(std::move(family)) {}

    Registry& add(std::string name, Factory factory, std::string summary = "")
    {
        for (const auto& e : entries_)
            if (e.name == name) throw std::logic_error("Registry " + family_ + ": '" + name + "' added twice");
        entries_.push_back({std::move(name), std::move(factory), std::move(summary)});
        return *this;
    }

    std::vector<std::string> names() const
    {
        std::vector<std::string> n;
        for (const auto& e : entries_) n.push_back(e.name);
        return n;
    }
    bool has(const std::string& name) const { return find(name) != nullptr; }
    const std::string& family() const { return family_; }

    // The product named `name`; an unknown name is a FatalError listing the valid ones.
    Product make(const std::string& name, Args... args) const
    {
        if (const auto* e = find(name)) return e->factory(std::forward<Args>(args)...);
        fatal(unknownMessage(name));
    }

    // The product named by `keyword` of `dict` (`deflt` when absent; "" makes it required),
    // with the error at the keyword's file and line.
    Product select(const Dictionary& dict, const std::string& keyword, const std::string& deflt, Args... args) const
    {
        const std::string name = deflt.empty() ? dict.getWord(keyword, names())
                                               : dict.getWordOrDefault(keyword, names(), deflt);
        return make(name, std::forward<Args>(args)...);
    }

    std::string unknownMessage(const std::string& name) const
    {
        std::string list;
        for (const auto& e : entries_) list += (list.empty() ? "" : ", ") + e.name;
        std::string msg = "unknown " + family_ + " '" + name + "'; valid choices: " + list;
        const std::string near = nearestWord(name, names());
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        return msg;
    }

    // "name  summary" per line, for -help and the documentation.
    std::string describe() const
    {
        std::string s;
        for (const auto& e : entries_) s += "    " + e.name + (e.summary.empty() ? "" : "  " + e.summary) + "\n";
        return s;
    }

private:
    struct Item
    {
        std::string name;
        Factory factory;
        std::string summary;
    };
    std::string family_;
    std::vector<Item> entries_;

    const Item* find(const std::string& name) const
    {
        for (const auto& e : entries_)
            if (e.name == name) return &e;
        return nullptr;
    }
};

} // namespace swf
