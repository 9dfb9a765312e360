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
  store_.commit_batch();
  open_ = false;
  store_.batch_open_ = false;
}

}  // namespace covernet::core
