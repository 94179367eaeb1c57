// A model's contact list, and what a running stepper holds of it
// (docs/step_loop.md#determinism).
//
// The sweep computes the contacts in its own order, on its own copy, so the
// model's list is never reordered. While a stepper runs, the copy's
// histories (shear forces, bond flags, bond slots) are the newer ones. So the
// list is read through contacts(), which first copies them back, and edited
// through edit_contacts(), which also tells the stepper to lay the list out
// again before its next step. A reader cannot see stale histories, and the
// step itself never pays for the copy.
#pragma once
#include <cstdint>
#include <vector>

#include "bpm/core/state.hpp"

namespace bpm {

// Implemented by the sweep of a stepper while it runs on a model.
class ContactMirror {
 public:
  // True once a step has changed the mirror's histories since the last write_back.
  bool pending = false;
  // Copies the mirror's histories into the model's list (its own order), clears pending.
  virtual void write_back(Contacts& model_contacts) = 0;
  // The model's list was edited: lay it out again before the next step.
  virtual void edited() = 0;
  // The mirror's order: the index in the model's list of its k-th contact,
  // the order in which the step sums each ball's forces; null while an edit
  // of the list waits to be laid out (the order is the old list's).
  virtual const std::vector<std::uint32_t>* step_order() const = 0;

 protected:
  ~ContactMirror() = default;
};

class ContactStore {
 public:
  ContactStore() = default;
  ContactStore(const ContactStore& o) : c_(o.get()) {}
  ContactStore(ContactStore&& o) noexcept : c_((o.sync(), std::move(o.c_))) {}
  ContactStore& operator=(const ContactStore& o) {
    if (this != &o) edit() = o.get();
    return *this;
  }
  ContactStore& operator=(ContactStore&& o) noexcept {
    if (this != &o) {
      o.sync();
      edit() = std::move(o.c_);
    }
    return *this;
  }

  const Contacts& get() const {
    sync();
    return c_;
  }
  Contacts& edit() {
    sync();
    if (mirror_) mirror_->edited();
    return c_;
  }
  // The order the running stepper sums forces in, or null when none runs
  // or the list was edited since its layout.
  const std::vector<std::uint32_t>* step_order() const {
    return mirror_ ? mirror_->step_order() : nullptr;
  }

  // The stepper's side: one mirror at a time; detach copies the histories back.
  void attach(ContactMirror* m);
  void detach(ContactMirror* m);

 private:
  void sync() const {
    if (mirror_ && mirror_->pending) mirror_->write_back(c_);
  }
  mutable Contacts c_;
  ContactMirror* mirror_ = nullptr;
};

}  // namespace bpm
