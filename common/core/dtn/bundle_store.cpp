#include "core/dtn/bundle_store.hpp"

#include <stdexcept>

namespace covernet::core {

BundleStore::Batch::Batch(BundleStore& store) : store_(store) {
  if (store_.batch_open_) throw std::logic_error("bundle store: a batch is already open");
  store_.begin_batch();
  store_.batch_open_ = true;
}

BundleStore::Batch::~Batch() {
  if (!open_) return;
  store_.rollback_batch();
  store_.batch_open_ = false;
}

void BundleStore::Batch::commit() {
  if (!open_) throw std::logic_error("bundle store: batch already committed");
  store_.commit_batch();
  open_ = false;
  store_.batch_open_ = false;
}

}  // namespace covernet::core
