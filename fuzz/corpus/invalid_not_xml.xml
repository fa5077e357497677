pbxshock deck, not XML <<<
