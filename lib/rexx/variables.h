// rexx: variable pools. A routine without PROCEDURE shares its caller's pool; PROCEDURE
// starts an empty one, and EXPOSE links names in it to the very same variables as the caller's.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

namespace rs::rexx {

struct Variable {
    std::string value;
    bool hasValue = false;
    // A dropped compound variable stays uninitialised even when its stem has a value.
    bool dropped = false;
};

struct Stem {
    std::string defaultValue;
    bool hasDefault = false;
    std::unordered_map<std::string, std::shared_ptr<Variable>> tails;
};

class VariablePool {
  public:
    const std::string* simple(const std::string& name) const {
        auto it = simple_.find(name);
        return it != simple_.end() && it->second->hasValue ? &it->second->value : nullptr;
    }
    void setSimple(const std::string& name, std::string value) {
        Variable& v = *simpleSlot(name);
        v.value = std::move(value);
        v.hasValue = true;
    }
    void dropSimple(const std::string& name) {
        auto it = simple_.find(name);
        if (it != simple_.end()) it->second->hasValue = false;
    }

    // The value of stem.tail, or null when it has none.
    const std::string* compound(const std::string& stem, const std::string& tail) const {
        auto s = stems_.find(stem);
        if (s == stems_.end()) return nullptr;
        const Stem& st = *s->second;
        auto t = st.tails.find(tail);
        if (t != st.tails.end()) {
            if (t->second->hasValue) return &t->second->value;
            if (t->second->dropped) return nullptr;
        }
        return st.hasDefault ? &st.defaultValue : nullptr;
    }
    void setCompound(const std::string& stem, const std::string& tail, std::string value) {
        Variable& v = *tailSlot(stem, tail);
        v.value = std::move(value);
        v.hasValue = true;
        v.dropped = false;
    }
    void dropCompound(const std::string& stem, const std::string& tail) {
        Variable& v = *tailSlot(stem, tail);
        v.hasValue = false;
        v.dropped = true;
    }

    const std::string* stemValue(const std::string& stem) const {
        auto s = stems_.find(stem);
        return s != stems_.end() && s->second->hasDefault ? &s->second->defaultValue : nullptr;
    }
    // `stem. = value` gives every compound variable of the stem that value.
    void setStem(const std::string& stem, const std::string& value) {
        Stem& s = *stemSlot(stem);
        s.hasDefault = true;
        s.defaultValue = value;
        for (auto& [tail, v] : s.tails) {
            v->value = value;
            v->hasValue = true;
            v->dropped = false;
        }
    }
    void dropStem(const std::string& stem) {
        auto s = stems_.find(stem);
        if (s == stems_.end()) return;
        s->second->hasDefault = false;
        for (auto& [tail, v] : s->second->tails) {
            v->hasValue = false;
            v->dropped = false;
        }
    }

    // EXPOSE: make `name` in this pool the caller's variable.
    void exposeSimple(VariablePool& caller, const std::string& name) {
        simple_[name] = caller.simpleSlot(name);
    }
    void exposeStem(VariablePool& caller, const std::string& stem) {
        stems_[stem] = caller.stemSlot(stem);
    }
    void exposeCompound(VariablePool& caller, const std::string& stem, const std::string& tail) {
        stemSlot(stem)->tails[tail] = caller.tailSlot(stem, tail);
    }

  private:
    std::shared_ptr<Variable>& simpleSlot(const std::string& name) {
        auto& slot = simple_[name];
        if (!slot) slot = std::make_shared<Variable>();
        return slot;
    }
    std::shared_ptr<Stem>& stemSlot(const std::string& stem) {
        auto& slot = stems_[stem];
        if (!slot) slot = std::make_shared<Stem>();
        return slot;
    }
    std::shared_ptr<Variable>& tailSlot(const std::string& stem, const std::string& tail) {
        auto& slot = stemSlot(stem)->tails[tail];
        if (!slot) slot = std::make_shared<Variable>();
        return slot;
    }

    std::unordered_map<std::string, std::shared_ptr<Variable>> simple_;
    std::unordered_map<std::string, std::shared_ptr<Stem>> stems_;
};

} // namespace rs::rexx
