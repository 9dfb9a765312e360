#include "core/dtn/store_batch.hpp"

#include <stdexcept>
#include <string>

namespace covernet::core {

StoreBatch::StoreBatch(Batchable& store) : store_(store) {
  if (store_.batch_open_) throw std::logic_error(std::string(store_.what_) + ": a batch is already open");
  store_.begin_batch();
  store_.batch_open_ = true;
}

StoreBatch::~StoreBatch() {
  if (!open_) return;
  store_.rollback_batch();
  store_.batch_open_ = false;
}

void StoreBatch::commit() {
  if (!open_) throw std::logic_error(std::string(store_.what_) + ": batch already committed");
  if (store_.hold_) {
    store_.held_ = true;
    open_ = false;
    return;
  }
  store_.commit_batch();
  open_ = false;
  store_.batch_open_ = false;
}

void Batchable::release_held() {
  if (!held_) return;
  held_ = false;
  batch_open_ = false;
  try {
    commit_batch();
  } catch (...) {
    rollback_batch();
    throw;
  }
}

}  // namespace covernet::core
