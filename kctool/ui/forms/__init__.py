"""Request forms generated from the protocol schema."""

from kctool.ui.forms.form import CommandForm, StructForm, TableEditor, VariantBox

__all__ = ["CommandForm", "StructForm", "TableEditor", "VariantBox"]
