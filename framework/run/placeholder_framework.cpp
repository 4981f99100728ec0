namespace trackbed { int framework_placeholder = 0; }
