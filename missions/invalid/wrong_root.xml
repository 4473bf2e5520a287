<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan invalid mission: the document element is not <mission> -->
<!-- expect-error: line 5: the root element is not <mission> -->
<plan>
  <name>not a mission</name>
</plan>
