#pragma once
// The sentence templates of the renderer (render.cpp): a key (the instruction type, slot or variant) and a text
// with placeholders — {turn} / {Turn} the turn phrase, {L} a landmark, {S} a street, {C} a street category, {d} a
// distance, {nth} an ordinal, {n} a count, {side} left / right, {dir} a cardinal direction, {first} / {second} the
// turns of a double turn.

#include <span>

namespace hnav::directions {

/// One sentence template: its pool (`key`) and its text.
struct SentenceTemplate {
  const char* key;
  const char* text;
};

/// Every template, in a fixed order (a template's id is its index).
std::span<const SentenceTemplate> sentenceTemplates();

}  // namespace hnav::directions
