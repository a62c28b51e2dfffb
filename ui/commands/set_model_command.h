#pragma once
// Training or loading a grammar replaces the document's model and where it is stored; undo
// puts the previous ones (possibly none) back. Models are shared and immutable, so both are
// kept by pointer.

#include <QString>
#include <QUndoCommand>
#include <memory>

#include "core/grammar/grammar_model.h"

namespace chaoreo {

class Document;

class SetModelCommand : public QUndoCommand {
 public:
  // `path`: the model's file, "" for a model trained and not saved yet.
  SetModelCommand(Document* document, std::shared_ptr<const GrammarModel> model,
                  const QString& path, const QString& text);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  std::shared_ptr<const GrammarModel> model_;
  QString path_;
  std::shared_ptr<const GrammarModel> previous_;
  QString previousPath_;
};

}  // namespace chaoreo
